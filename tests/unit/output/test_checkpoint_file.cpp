// The checkpoint container (output/checkpoint_file.hpp): sections come back byte for byte; a
// file that is not a checkpoint, of another format version, truncated or with one byte changed is
// refused naming the file and the fault.
#include <doctest/doctest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/output/checkpoint_file.hpp"

using wcmps::InputError;
using wcmps::output::CheckpointSection;
using wcmps::testing::OutputTestFolder;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

std::string refusal(const std::filesystem::path& p) {
  try {
    (void)wcmps::output::read_checkpoint_file(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("checkpoint file: sections round-trip byte for byte, binary included") {
  const OutputTestFolder tmp("checkpoint_file");
  std::string binary(1000, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = static_cast<char>(i * 37);
  const std::vector<CheckpointSection> in{{"meta", "{\"a\": 1}"}, {"field:position", binary}, {"empty", ""}};
  wcmps::output::write_checkpoint_file(tmp / "c.wcp", in);
  const auto out = wcmps::output::read_checkpoint_file(tmp / "c.wcp");
  REQUIRE(out.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(out[k].name == in[k].name);
    CHECK(out[k].bytes == in[k].bytes);
  }
  CHECK(wcmps::output::checkpoint_section(out, "empty", tmp / "c.wcp").bytes.empty());
  CHECK_THROWS_AS((void)wcmps::output::checkpoint_section(out, "run", tmp / "c.wcp"), InputError);
  for (const auto& e : std::filesystem::directory_iterator(tmp.path()))  // no temporary file left
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("checkpoint file: another magic, another version, truncation and a changed byte are refused") {
  const OutputTestFolder tmp("checkpoint_file_bad");
  wcmps::output::write_checkpoint_file(tmp / "c.wcp", {{"meta", std::string(200, 'x')}});
  const std::string good = slurp(tmp / "c.wcp");
  write_bytes(tmp / "magic.wcp", "WCMPSXXX" + good.substr(8));
  WCMPS_CHECK_CONTAINS(refusal(tmp / "magic.wcp"), "magic.wcp: not a wcmps checkpoint");
  std::string version = good;
  const std::uint32_t v = 99;
  std::memcpy(version.data() + 8, &v, sizeof v);
  write_bytes(tmp / "version.wcp", version);
  WCMPS_CHECK_CONTAINS(refusal(tmp / "version.wcp"), "format version 99, this wcmps reads version 1");
  for (std::size_t cut : {good.size() - 1, good.size() / 2, std::size_t{12}}) {
    CAPTURE(cut);
    write_bytes(tmp / "cut.wcp", good.substr(0, cut));
    const std::string why = refusal(tmp / "cut.wcp");
    CHECK(why != "(accepted)");
    WCMPS_CHECK_CONTAINS(why, "cut.wcp");
  }
  for (std::size_t at : {std::size_t{20}, good.size() / 2, good.size() - 3}) {
    CAPTURE(at);
    std::string flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ 1);
    write_bytes(tmp / "flip.wcp", flipped);
    WCMPS_CHECK_CONTAINS(refusal(tmp / "flip.wcp"), "the checksum does not match");
  }
  WCMPS_CHECK_CONTAINS(refusal(tmp / "missing.wcp"), "missing.wcp: not found");
}
