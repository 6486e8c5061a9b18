// The report of a 6 mm CFD case with interface snapshots, opened in a real browser (headless
// Chromium, Debian's `chromium`) as a user would: the page's scripts run without error (the page
// records any script error on its document element, and the scrubber its frame count, both read
// from the DOM Chromium dumps after loading), and the screenshot shows the pictures: it has at
// least 5000 more pixels in the liquid's blues than the same page without the snapshots (the
// initial interface, two discs of ~100 px diameter, covers ~8000 px in each of its nine pictures
// along the axis and isometric). Skipped, with a message, when /usr/bin/chromium is missing.
#include "interface_snapshot_case.hpp"

#include "support/run_command.hpp"
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kChromium = "/usr/bin/chromium";

// Chromium as root in a container: no sandbox, no GPU, nothing from the network, a fresh profile.
test_support::CommandResult run_chromium(const std::vector<std::string>& arguments,
                                         const fs::path& profile) {
  std::vector<std::string> argv = {"timeout",
                                   "120",
                                   kChromium.string(),
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--disable-quic",
                                   "--no-first-run",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--user-data-dir=" + profile.string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return test_support::run_command(argv);
}

struct Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba; // 4 bytes per pixel
};

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  return (std::uint32_t(std::uint8_t(bytes[at])) << 24) |
         (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) |
         std::uint32_t(std::uint8_t(bytes[at + 3]));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a);
  const int pb = std::abs(p - b);
  const int pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// An 8-bit RGB or RGBA, non-interlaced PNG (what Chromium's screenshot writes): the IDAT stream
// inflated with zlib and the per-row filters undone (PNG specification, section 9).
Image read_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || bytes.compare(1, 3, "PNG") != 0) {
    throw std::runtime_error(path.string() + " is not a PNG");
  }
  Image image;
  int channels = 0;
  std::string compressed;
  for (std::size_t at = 8; at + 8 <= bytes.size();) {
    const std::uint32_t length = big_endian(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    if (type == "IHDR") {
      image.width = big_endian(bytes, at + 8);
      image.height = big_endian(bytes, at + 12);
      const int colour_type = std::uint8_t(bytes[at + 17]);
      if (bytes[at + 16] != 8 || (colour_type != 2 && colour_type != 6) || bytes[at + 20] != 0) {
        throw std::runtime_error(path.string() + ": not an 8-bit RGB(A) non-interlaced PNG");
      }
      channels = colour_type == 6 ? 4 : 3;
    } else if (type == "IDAT") {
      compressed += bytes.substr(at + 8, length);
    }
    at += 12 + length;
  }
  const std::size_t stride = std::size_t(image.width) * channels;
  std::vector<std::uint8_t> raw((stride + 1) * image.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(compressed.data()),
                 compressed.size()) != Z_OK ||
      raw_size != raw.size()) {
    throw std::runtime_error(path.string() + ": the image data does not inflate");
  }
  std::vector<std::uint8_t> pixels(stride * image.height);
  for (std::size_t y = 0; y < image.height; ++y) {
    const int filter = raw[y * (stride + 1)];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= std::size_t(channels) ? pixels[y * stride + x - channels] : 0;
      const int b = y > 0 ? pixels[(y - 1) * stride + x] : 0;
      const int c =
          x >= std::size_t(channels) && y > 0 ? pixels[(y - 1) * stride + x - channels] : 0;
      const int value = raw[y * (stride + 1) + 1 + x];
      const int predictor = filter == 1   ? a
                            : filter == 2 ? b
                            : filter == 3 ? (a + b) / 2
                            : filter == 4 ? paeth(a, b, c)
                                          : 0;
      pixels[y * stride + x] = std::uint8_t(value + predictor);
    }
  }
  image.rgba.resize(std::size_t(image.width) * image.height * 4, 255);
  for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p) {
    for (int k = 0; k < channels; ++k) {
      image.rgba[4 * p + k] = pixels[p * channels + k];
    }
  }
  return image;
}

TEST(ReportBrowser, TheLiquidPicturesRenderInHeadlessChromium) {
  if (!fs::exists(kChromium)) {
    GTEST_SKIP() << kChromium.string()
                 << " is not installed (Debian package `chromium`, see scripts/install-deps.sh): "
                    "the report's browser check is skipped";
  }
  const test::SnapshotCase c;
  c.write_snapshots(4);
  const auto report = test_support::run_slosh({"report", c.scratch.path().string()});
  ASSERT_EQ(report.exit_code, 0) << report.output();
  const fs::path page = c.scratch.path() / "out" / "report.html";
  const std::string url = "file://" + page.string();

  const test_support::ScratchDirectory profile;
  const auto dom = run_chromium({"--dump-dom", url}, profile.path() / "dom");
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_EQ(dom.out.find("data-script-error=\""), std::string::npos)
      << dom.out.substr(0, dom.out.find("<body"));
  EXPECT_NE(dom.out.find("data-liquid-frames=\"4\""), std::string::npos)
      << "the scrubber's script did not run";
  EXPECT_NE(dom.out.find("frame 1 of 4: t = 0.00 s"), std::string::npos);

  // The liquid's pixels: those in its blues on the screenshot, less those on the screenshot of the
  // same page without the snapshots (the page's own blues: the colour key, the range input).
  const auto blue_pixels = [&](const std::string& name) {
    const fs::path png = c.scratch.path() / (name + ".png");
    const auto shot = run_chromium({"--window-size=1100,1400", "--screenshot=" + png.string(), url},
                                   profile.path() / name);
    EXPECT_EQ(shot.exit_code, 0) << shot.err;
    const Image image = read_png(png);
    EXPECT_EQ(image.width, 1100U);
    std::size_t count = 0;
    for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p) {
      const int r = image.rgba[4 * p];
      const int b = image.rgba[4 * p + 2];
      count += (b > r + 60 && b > 100) ? 1 : 0;
    }
    return count;
  };
  const std::size_t with_pictures = blue_pixels("with");
  fs::remove_all(c.scratch.path() / "out" / "vtk");
  ASSERT_EQ(test_support::run_slosh({"report", c.scratch.path().string()}).exit_code, 0);
  const std::size_t without = blue_pixels("without");
  std::printf("screenshot 1100 x 1400: %zu pixels in the liquid's blues with the pictures, %zu "
              "without; required difference 5000\n",
              with_pictures, without);
  EXPECT_GT(with_pictures, without + 5000);
}

} // namespace
} // namespace sloshkit::cli
