#include "serl/agents/binary_format.h"

#include <boost/crc.hpp>

namespace serl {
namespace {

constexpr std::string_view kMagic = "SERL";

std::uint32_t Crc32(std::string_view bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace

std::string PackSections(std::string_view kind,
                         const std::map<std::string, std::string>& sections) {
  ByteWriter w;
  w.bytes().append(kMagic);
  w.bytes().append(kind.substr(0, 4));
  w.Put<std::uint32_t>(kBinaryFormatVersion);
  w.Put<std::uint32_t>(static_cast<std::uint32_t>(sections.size()));
  for (const auto& [tag, payload] : sections) {
    w.PutString(tag);
    w.PutString(payload);
  }
  w.Put<std::uint32_t>(Crc32(w.bytes()));
  return w.bytes();
}

std::map<std::string, std::string> UnpackSections(std::string_view bytes, std::string_view kind,
                                                  const std::string& name) {
  if (bytes.size() < 16 || bytes.substr(0, 4) != kMagic)
    throw CheckpointError(name + ": not a serl file (no 'SERL' header)");
  if (bytes.substr(4, 4) != kind) {
    throw CheckpointError(name + ": a serl '" + std::string(bytes.substr(4, 4)) +
                          "' file where a '" + std::string(kind) + "' file was expected");
  }
  // The CRC first: any flipped byte is reported as corruption, not as a confusing shape error.
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  const std::uint32_t computed = Crc32(bytes.substr(0, bytes.size() - 4));
  ByteReader r(bytes.substr(8, bytes.size() - 12), name);
  const auto version = r.Get<std::uint32_t>("version");
  if (stored != computed) {
    throw CheckpointError(name + ": corrupt or truncated (CRC-32 " + std::to_string(computed) +
                          ", file says " + std::to_string(stored) + ")");
  }
  if (version != kBinaryFormatVersion) {
    throw CheckpointError(name + ": format version " + std::to_string(version) +
                          ", this build reads version " + std::to_string(kBinaryFormatVersion));
  }
  const auto count = r.Get<std::uint32_t>("section count");
  std::map<std::string, std::string> sections;
  for (std::uint32_t k = 0; k < count; ++k) {
    std::string tag = r.GetString("section tag");
    std::string payload = r.GetString("section '" + tag + "'");
    if (!sections.emplace(tag, std::move(payload)).second)
      r.Fail("section '" + tag + "' appears twice");
  }
  if (!r.AtEnd()) r.Fail("trailing bytes after the last section");
  return sections;
}

}  // namespace serl
