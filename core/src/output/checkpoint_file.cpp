// The checkpoint container (see checkpoint_file.hpp).
#include "wcmps/output/checkpoint_file.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/output/atomic_file.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <set>
#include <string_view>

namespace wcmps::output {

namespace {

static_assert(std::endian::native == std::endian::little, "the checkpoint format is little-endian");

constexpr std::string_view magic = "WCMPSCKP";

// FNV-1a, 64 bits, continued over successive chunks.
struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  }
};

class Writer {
 public:
  explicit Writer(AtomicFile& file) : file_(file) {}
  void bytes(const void* data, std::size_t n) {
    file_.write(data, n);
    sum_.add(data, n);
  }
  template <class T>
  void integer(T v) {
    bytes(&v, sizeof v);
  }
  std::uint64_t checksum() const { return sum_.h; }

 private:
  AtomicFile& file_;
  Fnv1a sum_;
};

class Reader {
 public:
  Reader(std::string_view data, const std::filesystem::path& path) : data_(data), path_(path) {}
  std::string_view take(std::size_t n, const char* what) {
    if (n > data_.size() - pos_)
      throw InputError(fmt::format("checkpoint {}: truncated (the file ends inside its {})", path_.string(), what));
    const std::string_view s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  T integer(const char* what) {
    T v{};
    std::memcpy(&v, take(sizeof v, what).data(), sizeof v);
    return v;
  }
  std::size_t position() const { return pos_; }

 private:
  std::string_view data_;
  const std::filesystem::path& path_;
  std::size_t pos_ = 0;
};

}  // namespace

void write_checkpoint_file(const std::filesystem::path& path, const std::vector<CheckpointSection>& sections) {
  AtomicFile file(path);
  Writer w(file);
  w.bytes(magic.data(), magic.size());
  w.integer<std::uint32_t>(checkpoint_format_version);
  w.integer<std::uint32_t>(static_cast<std::uint32_t>(sections.size()));
  for (const auto& s : sections) {
    w.integer<std::uint32_t>(static_cast<std::uint32_t>(s.name.size()));
    w.bytes(s.name.data(), s.name.size());
    w.integer<std::uint64_t>(s.bytes.size());
    w.bytes(s.bytes.data(), s.bytes.size());
  }
  const std::uint64_t sum = w.checksum();
  file.write(&sum, sizeof sum);
  file.commit();
}

std::vector<CheckpointSection> read_checkpoint_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(fmt::format("checkpoint {}: not found", path.string()));
  if (!std::filesystem::is_regular_file(status))
    throw InputError(fmt::format("checkpoint {}: not a regular file", path.string()));
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(fmt::format("checkpoint {}: cannot be read: {}", path.string(), ec.message()));
  if (size > max_bytes)
    throw InputError(
        fmt::format("checkpoint {}: {} bytes, more than the {} bytes a checkpoint of this run can hold "
                    "(its particle fields and at most 256 MiB of tables)",
                    path.string(), size, max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("checkpoint {}: cannot be opened", path.string()));
  // Read what the size said, and no more: a file that grows meanwhile is not read past the limit.
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size)
    throw InputError(
        fmt::format("checkpoint {}: cannot be read whole ({} of {} bytes)", path.string(), in.gcount(), size));
  if (data.size() < magic.size() || std::string_view(data).substr(0, magic.size()) != magic)
    throw InputError(fmt::format("checkpoint {}: not a wcmps checkpoint (no WCMPSCKP magic number)", path.string()));
  if (data.size() < magic.size() + 8 + 8)
    throw InputError(fmt::format("checkpoint {}: truncated ({} bytes)", path.string(), data.size()));
  const std::size_t body = data.size() - sizeof(std::uint64_t);
  Fnv1a sum;
  sum.add(data.data(), body);
  std::uint64_t stored = 0;
  std::memcpy(&stored, data.data() + body, sizeof stored);
  Reader r(std::string_view(data).substr(0, body), path);
  r.take(magic.size(), "magic number");
  const auto version = r.integer<std::uint32_t>("format version");
  if (version != checkpoint_format_version)
    throw InputError(fmt::format("checkpoint {}: format version {}, this wcmps reads version {}", path.string(),
                                 version, checkpoint_format_version));
  if (stored != sum.h)
    throw InputError(
        fmt::format("checkpoint {}: the checksum does not match: the file is corrupt or truncated", path.string()));
  const auto count = r.integer<std::uint32_t>("section count");
  std::vector<CheckpointSection> sections;
  std::set<std::string> names;
  for (std::uint32_t k = 0; k < count; ++k) {
    CheckpointSection s;
    s.name = std::string(r.take(r.integer<std::uint32_t>("section name length"), "section name"));
    s.bytes = std::string(r.take(r.integer<std::uint64_t>("section length"), "section"));
    if (!names.insert(s.name).second)
      throw InputError(fmt::format("checkpoint {}: section '{}' appears twice", path.string(), s.name));
    sections.push_back(std::move(s));
  }
  if (r.position() != body)
    throw InputError(fmt::format("checkpoint {}: {} bytes after the last section", path.string(), body - r.position()));
  return sections;
}

const CheckpointSection& checkpoint_section(const std::vector<CheckpointSection>& sections, const std::string& name,
                                            const std::filesystem::path& path) {
  for (const auto& s : sections)
    if (s.name == name) return s;
  throw InputError(fmt::format("checkpoint {}: has no section '{}'", path.string(), name));
}

}  // namespace wcmps::output
