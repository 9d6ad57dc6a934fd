#pragma once
// The checkpoint container (docs/robustness.md, "Checkpoints"): a versioned binary file of named
// sections, with a magic number and a checksum, written through AtomicFile (temporary file,
// fsync, rename). Layout, all integers little-endian:
//   "WCMPSCKP" | u32 format version | u32 section count
//   per section: u32 name length | name | u64 byte count | bytes
//   u64 FNV-1a checksum of every byte before it
// What the sections hold is simulation/checkpoint.cpp's business; this file only keeps them whole.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wcmps::output {

inline constexpr std::uint32_t checkpoint_format_version = 1;

struct CheckpointSection {
  std::string name;
  std::string bytes;  // raw bytes (a std::string owns them; it need not be text)
};

/// Writes the sections to `path` atomically; throws IoError.
void write_checkpoint_file(const std::filesystem::path& path, const std::vector<CheckpointSection>& sections);

/// Reads the sections back. InputError naming the file and what is wrong: missing, not a regular
/// file, larger than `max_bytes` (checked before anything is read: a checkpoint is input, and a
/// 20 GB file must not be read to learn that), not a wcmps checkpoint (magic), another format
/// version, truncated, a checksum that does not match, or two sections of one name.
std::vector<CheckpointSection> read_checkpoint_file(const std::filesystem::path& path,
                                                    std::uint64_t max_bytes = UINT64_MAX);

/// The section called `name`; InputError naming the file when there is none.
const CheckpointSection& checkpoint_section(const std::vector<CheckpointSection>& sections, const std::string& name,
                                            const std::filesystem::path& path);

}  // namespace wcmps::output
