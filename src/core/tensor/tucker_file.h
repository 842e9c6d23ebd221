// The model file (.mmm): one versioned binary file holding a Tucker model, its mode names, kinds and labels,
// and a free metadata string for the caller (skeleton, manifest, representation, arrangement...).
//
// Layout, all integers and doubles little-endian (doubles as IEEE-754 bit patterns), no padding:
//   header (32 bytes): "MMMODEL\0" | u32 version (kModelFileVersion) | u32 reserved = 0 |
//                      u64 payload bytes | u64 FNV-1a-64 of the payload
//   payload:           u32 order N | f64 dataNorm |
//                      N x { u64 dim I_n | u64 rank r_n | u8 kind (0 technical, 1 natural) | str name |
//                            u64 label count (0 or I_n) | labels: str each |
//                            u64 singular value count (0 or I_n) | f64 each }
//                      core: prod r_n f64 (mode 0 fastest) | N factors: I_n * r_n f64 (column-major) |
//                      str metadata
//   str = u64 byte length | bytes (UTF-8, not terminated)
// Reading checks, before any allocation, that every count fits in the bytes that are left, so a truncated,
// corrupted (checksum), foreign (magic) or newer (version) file is an mm::Error naming the file and the byte
// offset; never a crash or a huge allocation. Files are written through writeFileAtomic, and the same model
// always gives the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/tensor/hosvd.h"

namespace mm {

inline constexpr std::uint32_t kModelFileVersion = 1;
inline constexpr std::size_t kModelFileHeaderBytes = 32;

enum class ModeKind : std::uint8_t { Technical = 0, Natural = 1 };

struct ModeInfo {
  std::string name;  // e.g. "frame", "dof", "data", "actor", "style", "repetition"
  ModeKind kind = ModeKind::Technical;
  std::vector<std::string> labels;  // empty, or one per index of the mode (e.g. actor names, style names)
};

struct StoredModel {
  TuckerModel model;
  std::vector<ModeInfo> modes;  // one per model mode
  std::string metadata;         // opaque to this module
};

// FNV-1a 64-bit hash (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a64(std::string_view bytes);

// Errors: modes.size() != order, label counts other than 0 or I_n, core or factor shapes that disagree.
Result<std::string> encodeModelFile(const StoredModel& stored);
// `fileName` only names the source in error messages.
Result<StoredModel> decodeModelFile(std::string_view bytes, const std::string& fileName = "");

Status saveModelFile(const std::filesystem::path& path, const StoredModel& stored, const WriteOptions& options = {});
Result<StoredModel> loadModelFile(const std::filesystem::path& path);

}  // namespace mm
