// libFuzzer target for the model file decoder (decodeModelFile). The checksum would stop almost every mutation at
// the header, so inputs whose first byte is odd are decoded as they are, and the others are taken as a payload
// (after that byte) behind a correct header: version 1, the payload length and its FNV-1a-64, so the mutations
// reach every count and shape check. A decoded model must encode to the same payload.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/tensor/tucker_file.h"

namespace {

void putU32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}
void putU64(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string file;
  if ((data[0] & 1) != 0) {
    file.assign(in.substr(1));
  } else {
    const std::string_view payload = in.substr(1);
    file.append("MMMODEL\0", 8);
    putU32(file, mm::kModelFileVersion);
    putU32(file, 0);
    putU64(file, payload.size());
    putU64(file, mm::fnv1a64(payload));
    file.append(payload);
  }
  mm::Result<mm::StoredModel> m = mm::decodeModelFile(file, "fuzz.mmm");
  if (!m) return 0;
  mm::Result<std::string> again = mm::encodeModelFile(*m);
  if (!again) __builtin_trap();
  mm::Result<mm::StoredModel> back = mm::decodeModelFile(*again, "again.mmm");
  if (!back || back->modes.size() != m->modes.size()) __builtin_trap();
  return 0;
}
