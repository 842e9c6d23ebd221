#include "core/tensor/tucker_file.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace mm {

using Eigen::Index;

namespace {

constexpr char kMagic[8] = {'M', 'M', 'M', 'O', 'D', 'E', 'L', '\0'};

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void doubles(const double* p, Index n) {
    for (Index i = 0; i < n; ++i) f64(p[i]);
  }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Bounded little-endian reader: every read checks the bytes left; the first failure is kept in `error`.
class Reader {
 public:
  Reader(std::string_view data, std::size_t base, std::string file) : d_(data), base_(base), file_(std::move(file)) {}

  bool failed() const { return error_.has_value(); }
  const Error& error() const { return *error_; }
  std::size_t left() const { return d_.size() - pos_; }
  std::size_t offset() const { return base_ + pos_; }

  void fail(const std::string& what) {
    if (!error_) error_ = makeError(file_, 0, 0, "model file, at byte " + std::to_string(offset()) + ": " + what);
  }
  bool need(std::uint64_t n, const char* what) {
    if (failed()) return false;
    if (n > left()) {
      fail(std::string("file ends early (truncated?) reading ") + what + ": needs " + std::to_string(n) + " bytes, " +
           std::to_string(left()) + " left");
      return false;
    }
    return true;
  }
  std::uint64_t uint(int bytes, const char* what) {
    if (!need(static_cast<std::uint64_t>(bytes), what)) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(d_[pos_ + i])) << (8 * i);
    pos_ += static_cast<std::size_t>(bytes);
    return v;
  }
  double f64(const char* what) { return std::bit_cast<double>(uint(8, what)); }
  // n doubles into p; the caller has checked n * 8 <= left() before allocating p.
  void doubles(double* p, std::uint64_t n, const char* what) {
    for (std::uint64_t i = 0; i < n && !failed(); ++i) p[i] = f64(what);
  }
  std::string str(const char* what) {
    const std::uint64_t n = uint(8, what);
    if (!need(n, what)) return {};
    std::string s(d_.substr(pos_, static_cast<std::size_t>(n)));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }

 private:
  std::string_view d_;
  std::size_t pos_ = 0;
  std::size_t base_;
  std::string file_;
  std::optional<Error> error_;
};

Status validateStored(const StoredModel& s) {
  const TuckerModel& m = s.model;
  const int n = m.order();
  if (n < 1 || n > kMaxTensorOrder)
    return makeError("model file: a model needs 1 to 8 modes, got " + std::to_string(n));
  if (static_cast<int>(s.modes.size()) != n)
    return makeError("model file: " + std::to_string(s.modes.size()) + " mode descriptions for " + std::to_string(n) +
                     " modes");
  if (m.core.order() != n || m.core.dims() != m.ranks())
    return makeError("model file: core dims " + dimsString(m.core.dims()) + " do not match the factor ranks " +
                     dimsString(m.ranks()));
  for (int k = 0; k < n; ++k) {
    const auto& mode = s.modes[static_cast<size_t>(k)];
    const Index dim = m.factors[static_cast<size_t>(k)].rows();
    if (!mode.labels.empty() && static_cast<Index>(mode.labels.size()) != dim)
      return makeError("model file: mode " + std::to_string(k) + " (" + mode.name + ") has " +
                       std::to_string(mode.labels.size()) + " labels for " + std::to_string(dim) + " entries");
    const Index sv =
        k < static_cast<int>(m.singularValues.size()) ? m.singularValues[static_cast<size_t>(k)].size() : 0;
    if (sv != 0 && sv != dim)
      return makeError("model file: mode " + std::to_string(k) + " has " + std::to_string(sv) +
                       " singular values for " + std::to_string(dim) + " entries");
  }
  return okStatus();
}

// product of dims with an overflow guard; 0 on overflow.
std::uint64_t safeProduct(const std::vector<std::uint64_t>& v) {
  std::uint64_t p = 1;
  for (std::uint64_t x : v) {
    if (x != 0 && p > std::numeric_limits<std::uint64_t>::max() / x) return 0;
    p *= x;
  }
  return p;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

Result<std::string> encodeModelFile(const StoredModel& stored) {
  if (Status s = validateStored(stored); !s) return s.error();
  const TuckerModel& m = stored.model;
  Writer p;
  p.u32(static_cast<std::uint32_t>(m.order()));
  p.f64(m.dataNorm);
  for (int k = 0; k < m.order(); ++k) {
    const ModeInfo& mode = stored.modes[static_cast<size_t>(k)];
    const Eigen::MatrixXd& f = m.factors[static_cast<size_t>(k)];
    p.u64(static_cast<std::uint64_t>(f.rows()));
    p.u64(static_cast<std::uint64_t>(f.cols()));
    p.u8(static_cast<std::uint8_t>(mode.kind));
    p.str(mode.name);
    p.u64(mode.labels.size());
    for (const std::string& l : mode.labels) p.str(l);
    const bool hasSv =
        k < static_cast<int>(m.singularValues.size()) && m.singularValues[static_cast<size_t>(k)].size() > 0;
    p.u64(hasSv ? static_cast<std::uint64_t>(f.rows()) : 0);
    if (hasSv) p.doubles(m.singularValues[static_cast<size_t>(k)].data(), f.rows());
  }
  p.doubles(m.core.data(), m.core.size());
  for (const Eigen::MatrixXd& f : m.factors) p.doubles(f.data(), f.size());
  p.str(stored.metadata);

  Writer h;
  h.bytes().append(kMagic, sizeof kMagic);
  h.u32(kModelFileVersion);
  h.u32(0);
  h.u64(p.bytes().size());
  h.u64(fnv1a64(p.bytes()));
  h.bytes() += p.bytes();
  return std::move(h.bytes());
}

Result<StoredModel> decodeModelFile(std::string_view bytes, const std::string& fileName) {
  auto fail = [&](const std::string& what) { return makeError(fileName, 0, 0, "model file: " + what); };
  if (bytes.size() < kModelFileHeaderBytes)
    return fail("only " + std::to_string(bytes.size()) + " bytes, shorter than the 32-byte header (truncated?)");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return fail("not a modemorph model (no MMMODEL magic)");
  Reader header(bytes.substr(8, 24), 8, fileName);
  const std::uint64_t version = header.uint(4, "version");
  const std::uint64_t reserved = header.uint(4, "reserved");
  const std::uint64_t payloadBytes = header.uint(8, "payload size");
  const std::uint64_t checksum = header.uint(8, "checksum");
  if (version == 0 || version > kModelFileVersion)
    return fail("format version " + std::to_string(version) +
                (version > kModelFileVersion ? " is newer than" : " is not") + " this build's version " +
                std::to_string(kModelFileVersion) + "; rebuild the model or update modemorph");
  if (reserved != 0) return fail("reserved header field is " + std::to_string(reserved) + ", expected 0");
  const std::uint64_t have = bytes.size() - kModelFileHeaderBytes;
  if (payloadBytes != have)
    return fail("header announces " + std::to_string(payloadBytes) + " payload bytes but the file has " +
                std::to_string(have) + (payloadBytes > have ? " (truncated?)" : " (trailing bytes)"));
  const std::string_view payload = bytes.substr(kModelFileHeaderBytes);
  if (fnv1a64(payload) != checksum) return fail("checksum mismatch: the file is corrupted");

  Reader r(payload, kModelFileHeaderBytes, fileName);
  StoredModel s;
  TuckerModel& m = s.model;
  const std::uint64_t order = r.uint(4, "mode count");
  if (!r.failed() && (order < 1 || order > static_cast<std::uint64_t>(kMaxTensorOrder)))
    r.fail("mode count " + std::to_string(order) + " is outside 1..8");
  m.dataNorm = r.f64("data norm");
  std::vector<std::uint64_t> dims, ranks;
  for (std::uint64_t k = 0; k < order && !r.failed(); ++k) {
    const std::uint64_t dim = r.uint(8, "mode size"), rank = r.uint(8, "mode rank");
    if (!r.failed() && (dim < 1 || rank < 1 || rank > dim))
      r.fail("mode " + std::to_string(k) + " has size " + std::to_string(dim) + " and rank " + std::to_string(rank) +
             "; expected 1 <= rank <= size");
    // dim * rank doubles of the factor must fit in what is left (checked before anything is sized by it).
    if (!r.failed() && (rank > r.left() / 8 || dim > r.left() / 8 / rank))
      r.fail("mode " + std::to_string(k) + " is larger than the file");
    const std::uint64_t kind = r.uint(1, "mode kind");
    if (!r.failed() && kind > 1)
      r.fail("mode kind " + std::to_string(kind) + " is neither 0 (technical) nor 1 (natural)");
    ModeInfo info;
    info.kind = static_cast<ModeKind>(kind);
    info.name = r.str("mode name");
    const std::uint64_t labels = r.uint(8, "label count");
    if (!r.failed() && labels != 0 && labels != dim)
      r.fail("mode " + std::to_string(k) + " has " + std::to_string(labels) + " labels for size " +
             std::to_string(dim));
    for (std::uint64_t l = 0; l < labels && !r.failed(); ++l) info.labels.push_back(r.str("label"));
    const std::uint64_t sv = r.uint(8, "singular value count");
    if (!r.failed() && sv != 0 && sv != dim)
      r.fail("mode " + std::to_string(k) + " has " + std::to_string(sv) + " singular values");
    Eigen::VectorXd values;
    if (!r.failed() && r.need(sv * 8, "singular values")) {
      values.resize(static_cast<Index>(sv));
      r.doubles(values.data(), sv, "singular values");
    }
    m.singularValues.push_back(std::move(values));
    s.modes.push_back(std::move(info));
    dims.push_back(dim);
    ranks.push_back(rank);
  }
  if (r.failed()) return r.error();
  const std::uint64_t coreCount = safeProduct(ranks);
  if (coreCount == 0 || coreCount > r.left() / 8)
    r.fail("core of " + std::to_string(coreCount) + " entries is larger than the file");
  if (r.failed()) return r.error();
  TensorDims coreDims(ranks.begin(), ranks.end());
  m.core = Tensor(coreDims);
  r.doubles(m.core.data(), coreCount, "core");
  for (std::uint64_t k = 0; k < order && !r.failed(); ++k) {
    if (!r.need(dims[k] * ranks[k] * 8, "factor matrix")) break;
    Eigen::MatrixXd f(static_cast<Index>(dims[k]), static_cast<Index>(ranks[k]));
    r.doubles(f.data(), dims[k] * ranks[k], "factor matrix");
    m.factors.push_back(std::move(f));
  }
  s.metadata = r.str("metadata");
  if (r.failed()) return r.error();
  if (r.left() != 0) return fail(std::to_string(r.left()) + " unexpected bytes after the metadata");
  bool finite = m.core.values().allFinite() && std::isfinite(m.dataNorm);
  for (const auto& f : m.factors) finite = finite && f.allFinite();
  if (!finite) return fail("non-finite numbers in the core or factors");
  return s;
}

Status saveModelFile(const std::filesystem::path& path, const StoredModel& stored, const WriteOptions& options) {
  auto bytes = encodeModelFile(stored);
  if (!bytes) {
    Error e = bytes.error();
    e.file = path.string();
    return e;
  }
  return writeFileAtomic(path, *bytes, options);
}

Result<StoredModel> loadModelFile(const std::filesystem::path& path) {
  auto bytes = readFile(path);
  if (!bytes) return bytes.error();
  return decodeModelFile(*bytes, path.string());
}

}  // namespace mm
