// Atomic output files: content, replacement, clean-up without commit, and every failure reported.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "support/output_test_folder.hpp"
#include "support/vtu_reader.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/csv_writer.hpp"
#include "wcmps/output/pvd_writer.hpp"
#include "wcmps/output/vtu_writer.hpp"

using wcmps::IoError;
using wcmps::output::AtomicFile;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_whole_file;

namespace {

// Whether this process can create files in a folder without write permission (root can).
bool permissions_are_bypassed(const std::filesystem::path& folder) {
  std::FILE* probe = std::fopen((folder / "probe").c_str(), "wb");
  if (probe == nullptr) return false;
  std::fclose(probe);
  std::filesystem::remove(folder / "probe");
  return true;
}

// The message of the IoError that `write` throws (fails the test if it throws none).
template <class Write>
std::string io_error_message(Write write) {
  try {
    write();
  } catch (const IoError& error) {
    return error.what();
  }
  FAIL("no IoError was thrown");
  return {};
}

}  // namespace

TEST_CASE("write_file_atomically writes and replaces a file and leaves no temporary file") {
  const OutputTestFolder folder("atomic_write");
  const auto path = folder / "out.txt";
  wcmps::output::write_file_atomically(path, "first\n");
  CHECK(read_whole_file(path) == "first\n");
  wcmps::output::write_file_atomically(path, std::string("second\0binary", 13));
  CHECK(read_whole_file(path) == std::string("second\0binary", 13));
  wcmps::output::write_file_atomically(path, "");
  CHECK(read_whole_file(path).empty());
  CHECK(folder.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("AtomicFile publishes its chunks only on commit") {
  const OutputTestFolder folder("atomic_chunks");
  const auto path = folder / "data.bin";
  wcmps::output::write_file_atomically(path, "old");
  {
    AtomicFile file(path);
    CHECK(file.path() == path);
    CHECK(file.temporary_path().parent_path() == folder.path());
    CHECK(std::filesystem::exists(file.temporary_path()));
    const double values[] = {1.5, -2.25};
    file.write(values, sizeof values);
    file.write(std::string_view("tail"));
    CHECK(read_whole_file(path) == "old");  // not yet replaced
    file.commit();
    CHECK(file.committed());
    CHECK_FALSE(std::filesystem::exists(file.temporary_path()));
  }
  const std::string content = read_whole_file(path);
  REQUIRE(content.size() == 2 * sizeof(double) + 4);
  double first = 0;
  std::memcpy(&first, content.data(), sizeof first);
  CHECK(first == 1.5);
  CHECK(content.substr(16) == "tail");
  CHECK(folder.entries() == std::vector<std::string>{"data.bin"});
}

TEST_CASE("AtomicFile destroyed without commit leaves neither the file nor a temporary file") {
  const OutputTestFolder folder("atomic_abandon");
  std::filesystem::path temporary;
  {
    AtomicFile file(folder / "never.vtu");
    temporary = file.temporary_path();
    file.write("partial", 7);
  }
  CHECK_FALSE(std::filesystem::exists(temporary));
  CHECK(folder.entries().empty());

  // An existing target is left as it was.
  wcmps::output::write_file_atomically(folder / "kept.txt", "kept");
  {
    AtomicFile file(folder / "kept.txt");
    file.write("overwritten", 11);
  }
  CHECK(read_whole_file(folder / "kept.txt") == "kept");
  CHECK(folder.entries() == std::vector<std::string>{"kept.txt"});
}

TEST_CASE("writing into a missing folder throws IoError naming the path and the cause") {
  const OutputTestFolder folder("atomic_missing");
  const auto path = folder / "no_such_folder" / "out.csv";
  const std::string message = io_error_message([&] { wcmps::output::write_file_atomically(path, "x"); });
  CHECK(message.find(path.string()) != std::string::npos);
  CHECK(message.find("No such file or directory") != std::string::npos);
  CHECK(folder.entries().empty());

  // Every writer reports the same way.
  const double positions[] = {0.0, 0.0};
  wcmps::output::PointCloud cloud;
  cloud.count = 1;
  cloud.positions = positions;
  CHECK(io_error_message([&] { wcmps::output::write_vtu(path, cloud, 0.0); }).find(path.string()) != std::string::npos);
  CHECK(io_error_message([&] { wcmps::output::write_csv_snapshot(path, cloud, {}); }).find(path.string()) !=
        std::string::npos);
  wcmps::output::CsvTable table({"a"});
  CHECK(io_error_message([&] { table.write(path); }).find(path.string()) != std::string::npos);
  wcmps::output::PvdCollection collection(path);
  CHECK(io_error_message([&] { collection.add(0.0, "a.vtu"); }).find(path.string()) != std::string::npos);
  CHECK(collection.entries().empty());
  CHECK(folder.entries().empty());
}

TEST_CASE("writing into a read-only folder throws IoError and leaves nothing behind") {
  const OutputTestFolder folder("atomic_readonly");
  const auto locked = folder / "locked";
  std::filesystem::create_directory(locked);
  std::filesystem::permissions(locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  if (permissions_are_bypassed(locked)) {
    // Running as root (as CI does): permission bits do not stop the process, so there is nothing to test.
    MESSAGE("skipped: this process can write into read-only folders (root)");
    return;
  }
  const auto path = locked / "out.vtu";
  const std::string message = io_error_message([&] { wcmps::output::write_file_atomically(path, "x"); });
  CHECK(message.find(path.string()) != std::string::npos);
  CHECK(message.find("Permission denied") != std::string::npos);
  CHECK(std::filesystem::is_empty(locked));
}

TEST_CASE("renaming over a folder fails with IoError and removes the temporary file") {
  const OutputTestFolder folder("atomic_rename");
  std::filesystem::create_directories(folder / "taken" / "inside");
  const std::string message = io_error_message([&] { wcmps::output::write_file_atomically(folder / "taken", "x"); });
  CHECK(message.find((folder / "taken").string()) != std::string::npos);
  CHECK(folder.entries() == std::vector<std::string>{"taken"});
}

TEST_CASE("a full device is detected by the checked writes and flushes") {
  // /dev/full accepts the open and fails every write with ENOSPC: the stream functions that
  // AtomicFile uses for its writes and its commit must report it.
  if (!std::filesystem::exists("/dev/full")) {
    MESSAGE("skipped: no /dev/full on this system");
    return;
  }
  const std::filesystem::path device = "/dev/full";
  {
    std::FILE* stream = std::fopen(device.c_str(), "wb");
    REQUIRE(stream != nullptr);
    // A small write lands in the stream's buffer; the flush is where the disk's answer arrives.
    wcmps::output::write_to_stream(stream, "abc", 3, device);
    const std::string message = io_error_message([&] { wcmps::output::flush_stream(stream, device); });
    CHECK(message.find("/dev/full") != std::string::npos);
    CHECK(message.find("No space left on device") != std::string::npos);
    std::fclose(stream);
  }
  {
    std::FILE* stream = std::fopen(device.c_str(), "wb");
    REQUIRE(stream != nullptr);
    // A write larger than the buffer reaches the device at once and falls short.
    const std::vector<char> block(1 << 20, 'x');
    const std::string message =
        io_error_message([&] { wcmps::output::write_to_stream(stream, block.data(), block.size(), device); });
    CHECK(message.find("No space left on device") != std::string::npos);
    std::fclose(stream);
  }
}
