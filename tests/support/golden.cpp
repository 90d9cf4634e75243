// Golden-image comparison with actual and diff images written on failure.
#include "support/golden.hpp"

#include <cstdlib>
#include <filesystem>

#include "facet/core/error.hpp"
#include "facet/core/image_compare.hpp"
#include "facet/core/png.hpp"
#include "support/paths.hpp"

namespace facet::testing {
namespace {

bool updating() {
  const char* v = std::getenv("FACET_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

}  // namespace

::testing::AssertionResult matches_golden(const ByteImageView& actual, const std::string& name,
                                          const GoldenTolerance& tolerance) {
  const std::string golden = golden_dir() + "/" + name + ".png";
  if (updating()) {
    write_png(golden, actual);
    return ::testing::AssertionSuccess() << "updated " << golden;
  }
  const std::string out_dir = test_output_dir();
  std::filesystem::create_directories(out_dir);
  const std::string actual_path = out_dir + "/" + name + ".actual.png";
  const ImageRgba8 got = to_rgba8(actual);

  if (!std::filesystem::exists(golden)) {
    write_png(actual_path, got);
    return ::testing::AssertionFailure()
           << "golden image " << golden << " is missing; the actual image is " << actual_path
           << " (review it, then run `make update-goldens`)";
  }
  ImageRgba8 expected;
  try {
    expected = to_rgba8(read_png(golden));
  } catch (const Error& e) {
    return ::testing::AssertionFailure() << e.what();
  }
  if (expected.width() != got.width() || expected.height() != got.height()) {
    write_png(actual_path, got);
    return ::testing::AssertionFailure()
           << name << ": size " << got.width() << "x" << got.height() << " but the golden is "
           << expected.width() << "x" << expected.height() << "; actual image: " << actual_path;
  }
  const ImageDiff diff = compare(expected, got, tolerance.max_channel_diff);
  if (diff.differing_pixels <= tolerance.max_differing_pixels) {
    return ::testing::AssertionSuccess();
  }
  const std::string diff_path = out_dir + "/" + name + ".diff.png";
  write_png(actual_path, got);
  write_png(diff_path, diff_image(expected, got, tolerance.max_channel_diff));
  return ::testing::AssertionFailure()
         << name << ": " << diff.differing_pixels << " pixels differ by more than "
         << tolerance.max_channel_diff << " (allowed " << tolerance.max_differing_pixels
         << "), max channel difference " << diff.max_diff << ", PSNR " << diff.psnr
         << " dB; actual: " << actual_path << ", diff: " << diff_path;
}

}  // namespace facet::testing
