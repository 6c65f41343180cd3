#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace serl {

// A checkpoint or policy file that cannot be used: truncated, corrupt, of another version, or
// of other shapes than the program expects. The message names the file and the problem.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Appends little-endian scalars, strings and Eigen arrays to a byte string.
class ByteWriter {
 public:
  template <typename T>
  void Put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void PutString(std::string_view s) {
    Put<std::uint64_t>(s.size());
    out_.append(s);
  }
  // Rows, columns, then the values column-major.
  template <typename Derived>
  void PutMatrix(const Eigen::DenseBase<Derived>& m) {
    using T = typename Derived::Scalar;
    Put<std::uint64_t>(m.rows());
    Put<std::uint64_t>(m.cols());
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> dense = m;
    out_.append(reinterpret_cast<const char*>(dense.data()), sizeof(T) * dense.size());
  }
  const std::string& bytes() const { return out_; }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads what ByteWriter wrote, never past the end: a short read throws CheckpointError naming
// `context` (the file and section) and the offset.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string context)
      : bytes_(bytes), context_(std::move(context)) {}

  template <typename T>
  T Get(std::string_view what) {
    static_assert(std::is_arithmetic_v<T>);
    Need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::string GetString(std::string_view what) {
    const std::uint64_t n = Get<std::uint64_t>(what);
    Need(n, what);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  template <typename T>
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> GetMatrix(std::string_view what) {
    const std::uint64_t rows = Get<std::uint64_t>(what);
    const std::uint64_t cols = Get<std::uint64_t>(what);
    if (rows > (1u << 30) || cols > (1u << 30) || rows * cols > (1ull << 32))
      Fail(std::string(what) + ": implausible shape " + std::to_string(rows) + "x" +
           std::to_string(cols));
    Need(rows * cols * sizeof(T), what);
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m(rows, cols);
    // An empty matrix has no storage: memcpy to its null data() would be undefined.
    if (m.size() > 0) std::memcpy(m.data(), bytes_.data() + pos_, rows * cols * sizeof(T));
    pos_ += rows * cols * sizeof(T);
    return m;
  }
  bool AtEnd() const { return pos_ == bytes_.size(); }
  [[noreturn]] void Fail(const std::string& message) const {
    throw CheckpointError(context_ + ": " + message);
  }
  const std::string& context() const { return context_; }

 private:
  void Need(std::uint64_t n, std::string_view what) const {
    if (n > bytes_.size() - pos_) {
      Fail("truncated: " + std::string(what) + " needs " + std::to_string(n) + " bytes at offset " +
           std::to_string(pos_) + ", " + std::to_string(bytes_.size() - pos_) + " left");
    }
  }

  std::string_view bytes_;
  std::string context_;
  std::uint64_t pos_{0};
};

// The container of every serl binary file:
//   "SERL" | kind (4 chars: "CKPT", "PLCY") | version u32 | section count u32 |
//   sections: tag (string) | payload (string) | CRC-32 u32 of all preceding bytes.
// Sections are independent, so a reader takes the ones it knows.
inline constexpr std::uint32_t kBinaryFormatVersion = 1;

std::string PackSections(std::string_view kind, const std::map<std::string, std::string>& sections);
// Checks magic, kind, version, framing and CRC before returning anything; `name` (the file)
// appears in every error.
std::map<std::string, std::string> UnpackSections(std::string_view bytes, std::string_view kind,
                                                  const std::string& name);

}  // namespace serl
