// The image metrics against answers known without them: identical images, growing shifts, swapped inputs, black
// against white from the FLIP paper's definition with published CIELAB values, SSIM and PSNR by hand, and the
// `lucent compare` command on files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "core/file.h"
#include "metrics/image_metrics.h"
#include "test_files.h"

namespace lucent {
namespace {

ImageRGBA32F constantImage(int width, int height, float r, float g, float b) {
  ImageRGBA32F image{width, height, {}};
  for (int i = 0; i < width * height; ++i) image.pixels.insert(image.pixels.end(), {r, g, b, 1.0f});
  return image;
}

// A coloured HDR image: a smooth gradient times seeded noise, luminances spanning about 0.01 to 10.
ImageRGBA32F hdrImage(int width, int height, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> logValue(std::log(0.01f), std::log(10.0f)), tint(0.5f, 1.0f);
  ImageRGBA32F image{width, height, {}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float base = std::exp(logValue(random)) * (0.5f + 0.5f * static_cast<float>(x) / static_cast<float>(width));
      image.pixels.insert(image.pixels.end(), {base * tint(random), base * tint(random), base * tint(random), 1.0f});
    }
  return image;
}

ImageRGBA32F transformed(const ImageRGBA32F& image, float scale, float offset) {
  ImageRGBA32F out = image;
  for (size_t i = 0; i < out.pixels.size(); ++i)
    if (i % 4 != 3) out.pixels[i] = out.pixels[i] * scale + offset;
  return out;
}

ImageRGBA32F mirrored(const ImageRGBA32F& image) {
  ImageRGBA32F out = image;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 4; ++c)
        out.pixels[(static_cast<size_t>(y) * image.width + x) * 4 + c] =
            image.pixels[(static_cast<size_t>(y) * image.width + (image.width - 1 - x)) * 4 + c];
  return out;
}

TEST(Metrics, CsfKernelsSumToOneAndTheSeparableFilterMatchesThem) {
  for (CsfChannel channel : {CsfChannel::Achromatic, CsfChannel::RedGreen, CsfChannel::BlueYellow}) {
    SCOPED_TRACE(static_cast<int>(channel));
    int radius = 0;
    std::vector<float> kernel = flipCsfKernel(channel, kFlipDefaultPixelsPerDegree, radius);
    EXPECT_EQ(radius, 10);  // ceil(3 sqrt(0.04 / (2 pi^2)) * 67) = ceil(9.05)
    double sum = 0.0;
    for (float v : kernel) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-5);
    int size = 2 * radius + 1;
    EXPECT_FLOAT_EQ(kernel[0], kernel[static_cast<size_t>(size) * size - 1]);  // radially symmetric
    EXPECT_FLOAT_EQ(kernel[radius], kernel[static_cast<size_t>(radius) * size]);

    // Separable filtering (edges clamped) against the brute-force 2D convolution with the explicit kernel.
    int w = 23, h = 17;
    std::mt19937 random(7);
    std::uniform_real_distribution<float> value(-50.0f, 100.0f);
    std::vector<float> plane(static_cast<size_t>(w) * h);
    for (float& v : plane) v = value(random);
    std::vector<float> filtered = flipCsfFilter(plane, w, h, channel, kFlipDefaultPixelsPerDegree);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double expected = 0.0;
        for (int j = -radius; j <= radius; ++j)
          for (int i = -radius; i <= radius; ++i)
            expected += kernel[static_cast<size_t>(j + radius) * size + (i + radius)] *
                        plane[static_cast<size_t>(std::clamp(y + j, 0, h - 1)) * w + std::clamp(x + i, 0, w - 1)];
        // float accumulation over 441 taps of values up to 100: a few 1e-4 absolute.
        ASSERT_NEAR(filtered[static_cast<size_t>(y) * w + x], expected, 2e-3) << x << "," << y;
      }
  }
}

TEST(Metrics, FeatureKernelsHaveUnitPositiveAndNegativeWeights) {
  // sigma = 0.5 * 0.082 * 67 = 2.747 pixels, radius ceil(3 sigma) = 9.
  std::vector<float> gauss = flipFeatureGaussian(kFlipDefaultPixelsPerDegree);
  ASSERT_EQ(gauss.size(), 19u);
  double gaussSum = 0.0;
  for (float v : gauss) gaussSum += v;
  EXPECT_NEAR(gaussSum, 1.0, 1e-6);
  for (bool points : {false, true}) {
    std::vector<float> k = flipFeatureKernel(points, kFlipDefaultPixelsPerDegree);
    ASSERT_EQ(k.size(), 19u);
    double positive = 0.0, negative = 0.0;
    for (float v : k) (v > 0 ? positive : negative) += v;
    EXPECT_NEAR(positive, 1.0, 1e-6);
    EXPECT_NEAR(negative, -1.0, 1e-6);
    for (size_t i = 0; i < k.size(); ++i) EXPECT_FLOAT_EQ(k[i], points ? k[k.size() - 1 - i] : -k[k.size() - 1 - i]);
  }
}

TEST(Metrics, IdenticalImagesHaveNoError) {
  ImageRGBA32F image = hdrImage(40, 32, 1);
  ImageComparison c = compareImages(image, image, "a.exr", "a.exr");
  EXPECT_EQ(c.ldrFlip.max, 0.0f);
  EXPECT_EQ(c.ldrFlip.mean, 0.0f);
  ASSERT_TRUE(c.hdrFlip);
  EXPECT_EQ(c.hdrFlip->map.max, 0.0f);
  EXPECT_EQ(c.relMse, 0.0);
  EXPECT_EQ(c.smape, 0.0);
  EXPECT_EQ(c.bias, 0.0);
  EXPECT_TRUE(std::isinf(c.psnr) && c.psnr > 0);
  EXPECT_NEAR(c.ssim, 1.0, 1e-12);
  EXPECT_TRUE(c.normalised);
}

TEST(Metrics, GrowingScaleAndOffsetGiveGrowingErrors) {
  ImageRGBA32F reference = hdrImage(48, 40, 2);
  for (bool offset : {false, true}) {
    SCOPED_TRACE(offset ? "offset" : "scale");
    ImageComparison previous;
    for (int step = 1; step <= 5; ++step) {
      float amount = 0.1f * static_cast<float>(step * step);  // 0.1, 0.4, 0.9, 1.6, 2.5
      ImageRGBA32F test =
          offset ? transformed(reference, 1.0f, 0.1f * amount) : transformed(reference, 1.0f + amount, 0);
      ImageComparison c = compareImages(test, reference, "test", "reference");
      EXPECT_GT(c.ldrFlip.mean, 0.0f);
      if (step > 1) {
        EXPECT_GT(c.ldrFlip.mean, previous.ldrFlip.mean) << step;
        EXPECT_GT(c.hdrFlip->map.mean, previous.hdrFlip->map.mean) << step;
        EXPECT_GT(c.relMse, previous.relMse) << step;
        EXPECT_GT(c.smape, previous.smape) << step;
        EXPECT_GT(c.bias, previous.bias) << step;
        EXPECT_LT(c.psnr, previous.psnr) << step;
        EXPECT_LT(c.ssim, previous.ssim) << step;
      }
      previous = c;
    }
  }
}

TEST(Metrics, SymmetricMetricsDoNotCareWhichImageIsTheReference) {
  ImageRGBA32F a = hdrImage(36, 28, 3);
  ImageRGBA32F b = mirrored(a);  // the same pixels, so the same mean luminance and normalisation
  ImageRGBA32F aDisplay = toneMapClampSrgb(a, 0.0f), bDisplay = toneMapClampSrgb(b, 0.0f);
  // HyAB, the colour remapping and the feature difference are all symmetric, so FLIP is, bit for bit.
  EXPECT_EQ(flipColorError(aDisplay, bDisplay, 67.0f).values, flipColorError(bDisplay, aDisplay, 67.0f).values);
  EXPECT_EQ(flipFeatureError(aDisplay, bDisplay, 67.0f).values, flipFeatureError(bDisplay, aDisplay, 67.0f).values);
  ErrorMap ab = ldrFlip(a, b), ba = ldrFlip(b, a);
  EXPECT_EQ(ab.values, ba.values);
  EXPECT_GT(ab.mean, 0.05f);
  // The two means differ only in summation order.
  EXPECT_NEAR(smape(a, b), smape(b, a), 1e-9);
  EXPECT_GT(smape(a, b), 0.1);
  EXPECT_EQ(psnr(aDisplay, bDisplay), psnr(bDisplay, aDisplay));
  EXPECT_NEAR(ssim(aDisplay, bDisplay), ssim(bDisplay, aDisplay), 1e-12);
}

TEST(Metrics, BlackAgainstWhiteFromThePaperDefinition) {
  // Published CIELAB (D65) of the sRGB primaries green and blue, Hunt-adjusted (a, b scaled by L / 100).
  auto hunt = [](double l, double a, double b) { return std::array<double, 3>{l, a * l / 100, b * l / 100}; };
  auto green = hunt(87.7347, -86.1827, 83.1793), blue = hunt(32.2970, 79.1875, -107.8602);
  double hyabGreenBlue = std::abs(green[0] - blue[0]) + std::hypot(green[1] - blue[1], green[2] - blue[2]);
  double cmax = std::pow(hyabGreenBlue, 0.7);
  EXPECT_NEAR(flipMaxColorDifference(), cmax, 0.01);
  // Black (L* 0) against white (L* 100): HyAB = 100, above p_c * cmax, so the upper branch of the remapping; a
  // constant image has no features, so FLIP = Delta E_c.
  double e = std::pow(100.0, 0.7);
  double expected = 0.95 + (e - 0.4 * cmax) / (cmax - 0.4 * cmax) * (1.0 - 0.95);
  EXPECT_NEAR(expected, 0.967, 0.001);
  ImageRGBA32F black = constantImage(16, 12, 0, 0, 0), white = constantImage(16, 12, 1, 1, 1);
  ErrorMap map = ldrFlip(black, white);
  EXPECT_NEAR(map.mean, expected, 1e-3);  // absorbs the published Lab values' rounding and float feature residue
  EXPECT_NEAR(map.min, expected, 1e-3);
  EXPECT_NEAR(map.max, expected, 1e-3);
}

TEST(Metrics, PsnrAndSsimByHand) {
  // Two grey pixels (luma = grey value): test (0.5, 0.2), reference (0.5, 0.4).
  ImageRGBA32F test{2, 1, {0.5f, 0.5f, 0.5f, 1, 0.2f, 0.2f, 0.2f, 1}};
  ImageRGBA32F reference{2, 1, {0.5f, 0.5f, 0.5f, 1, 0.4f, 0.4f, 0.4f, 1}};
  EXPECT_NEAR(psnr(test, reference), 10.0 * std::log10(1.0 / (3 * 0.04 / 6)), 1e-5);  // MSE 0.02
  // The 11x11 window cut to the 2x1 image: weights 1 (own pixel) and exp(-1 / (2 * 1.5^2)) (the other), renormalised.
  double q = std::exp(-1.0 / 4.5), self = 1.0 / (1.0 + q), other = q / (1.0 + q);
  double x[2] = {0.5, 0.2}, y[2] = {0.5, 0.4}, c1 = 1e-4, c2 = 9e-4, expected = 0.0;
  for (int p = 0; p < 2; ++p) {
    int o = 1 - p;
    double mx = self * x[p] + other * x[o], my = self * y[p] + other * y[o];
    double vx = self * x[p] * x[p] + other * x[o] * x[o] - mx * mx;
    double vy = self * y[p] * y[p] + other * y[o] * y[o] - my * my;
    double cxy = self * x[p] * y[p] + other * x[o] * y[o] - mx * my;
    expected += 0.5 * (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
  }
  EXPECT_NEAR(ssim(test, reference), expected, 1e-6);
  // Constant images: no variance, SSIM = (2ab + C1) / (a^2 + b^2 + C1).
  EXPECT_NEAR(ssim(constantImage(5, 4, 0.3f, 0.3f, 0.3f), constantImage(5, 4, 0.6f, 0.6f, 0.6f)),
              (2 * 0.3 * 0.6 + c1) / (0.09 + 0.36 + c1), 1e-6);
}

TEST(Metrics, RelMseSmapeAndBiasByHandAndScaleInvariant) {
  // Reference luminance 2, test 3: normalised 1 and 1.5.
  for (float scale : {1.0f, 1000.0f}) {
    ImageRGBA32F reference = constantImage(3, 2, 2 * scale, 2 * scale, 2 * scale);
    ImageRGBA32F test = constantImage(3, 2, 3 * scale, 3 * scale, 3 * scale);
    EXPECT_NEAR(relMse(test, reference), 0.25 / (1.0 + 0.01), 1e-6);
    EXPECT_NEAR(smape(test, reference), 0.5 / (2.5 + 0.01), 1e-6);
    EXPECT_NEAR(relativeBias(test, reference), 0.5, 1e-6);
    EXPECT_NEAR(relativeBias(reference, test), -1.0 / 3.0, 1e-6);
  }
}

TEST(Metrics, HdrFlipExposuresFollowTheReferenceLuminance) {
  // ACES input that maps to 0.85, by bisection on the tone mapper itself.
  float lo = 0, hi = 100;
  for (int i = 0; i < 100; ++i) (acesToneMap(0.5f * (lo + hi)) < 0.85f ? lo : hi) = 0.5f * (lo + hi);
  // Grey pixels of luminance 0.5, 1, 8: median 1, max 8, so start log2(x / 8), stop log2(x), three exposures.
  ImageRGBA32F reference{3, 1, {0.5f, 0.5f, 0.5f, 1, 1, 1, 1, 1, 8, 8, 8, 1}};
  HdrFlipExposures range = hdrFlipExposureRange(reference);
  EXPECT_NEAR(range.start, std::log2(lo / 8.0f), 1e-3);
  EXPECT_NEAR(range.stop, std::log2(lo), 1e-3);
  EXPECT_EQ(range.count, 3);
  EXPECT_NEAR(lo, 2.12f, 0.01f);  // for the record: ACES(0.6 x) = 0.85 at x = 2.12
  // A black reference has no exposure range to find: two exposures at 0.
  HdrFlipExposures black = hdrFlipExposureRange(constantImage(4, 4, 0, 0, 0));
  EXPECT_EQ(black.start, 0.0f);
  EXPECT_EQ(black.stop, 0.0f);
  EXPECT_EQ(black.count, 2);
  // A mostly black reference: the median is raised to 2^-20 of the maximum.
  ImageRGBA32F dark = constantImage(5, 1, 0, 0, 0);
  dark.pixels[0] = dark.pixels[1] = dark.pixels[2] = 4.0f;
  HdrFlipExposures darkRange = hdrFlipExposureRange(dark);
  EXPECT_NEAR(darkRange.stop - darkRange.start, 20.0f, 1e-3);
  EXPECT_EQ(darkRange.count, 20);
}

TEST(Metrics, NonFinitePixelsAndBlackReferencesGiveFiniteResults) {
  ImageRGBA32F reference = hdrImage(24, 20, 4), test = transformed(reference, 1.2f, 0);
  float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  test.pixels[0] = nan;
  test.pixels[5] = inf;
  test.pixels[10] = -inf;
  reference.pixels[40] = nan;
  ImageComparison c = compareImages(test, reference, "t.exr", "r.exr");
  EXPECT_EQ(c.testNonFinite, 3);
  EXPECT_EQ(c.referenceNonFinite, 1);
  for (double v : {double(c.ldrFlip.mean), double(c.hdrFlip->map.mean), c.relMse, c.smape, c.bias, c.psnr, c.ssim})
    EXPECT_TRUE(std::isfinite(v)) << v;
  EXPECT_LE(c.ldrFlip.max, 1.0f);
  EXPECT_LE(c.hdrFlip->map.max, 1.0f);
  // The standalone functions are safe on the raw images too.
  EXPECT_TRUE(std::isfinite(relMse(test, reference)) && std::isfinite(smape(test, reference)));
  EXPECT_TRUE(std::isfinite(ldrFlip(test, reference).mean));

  ImageRGBA32F black = constantImage(20, 16, 0, 0, 0);
  ImageComparison none = compareImages(black, black, "b.exr", "b.exr");
  EXPECT_FALSE(none.normalised);
  EXPECT_EQ(none.ldrFlip.max, 0.0f);
  EXPECT_EQ(none.hdrFlip->map.max, 0.0f);
  EXPECT_EQ(none.relMse, 0.0);
  EXPECT_EQ(none.smape, 0.0);
  EXPECT_EQ(none.bias, 0.0);
  EXPECT_TRUE(std::isinf(none.psnr));
  EXPECT_NEAR(none.ssim, 1.0, 1e-12);
  ImageComparison some = compareImages(constantImage(20, 16, 0.5f, 0.5f, 0.5f), black, "g.exr", "b.exr");
  EXPECT_FALSE(some.normalised);
  EXPECT_NEAR(some.bias, 0.5, 1e-6);  // the plain difference of means
  EXPECT_NEAR(some.relMse, 0.25 / 0.01, 1e-3);
  for (double v : {double(some.ldrFlip.mean), double(some.hdrFlip->map.mean), some.smape, some.psnr, some.ssim})
    EXPECT_TRUE(std::isfinite(v)) << v;
}

TEST(Metrics, SizeMismatchIsAnErrorNamingBothImages) {
  try {
    compareImages(constantImage(4, 4, 1, 1, 1), constantImage(4, 3, 1, 1, 1), "render.exr", "ref.exr");
    FAIL();
  } catch (const Error& error) {
    std::string message = error.what();
    EXPECT_EQ(message, "render.exr is 4x4 but ref.exr is 4x3: images to compare must be the same size");
  }
  EXPECT_THROW(ldrFlip(constantImage(2, 2, 0, 0, 0), constantImage(3, 2, 0, 0, 0)), Error);
}

TEST(Metrics, HeatmapColoursAndLegend) {
  // The colour map is ordered: its luma grows with the error, from near black.
  float previous = -1.0f;
  for (int i = 0; i <= 100; ++i) {
    glm::vec3 c = errorColorMap(static_cast<float>(i) / 100.0f);
    float luma = 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
    EXPECT_GT(luma, previous) << i;
    previous = luma;
  }
  EXPECT_LT(errorColorMap(0.0f).x + errorColorMap(0.0f).y, 0.01f);
  EXPECT_EQ(errorColorMap(-1.0f), errorColorMap(0.0f));
  EXPECT_EQ(errorColorMap(2.0f), errorColorMap(1.0f));

  ErrorMap map{4, 2, {0, 0.25f, 0.5f, 1, 1, 1, 1, 1}, 0.72f, 0.0f, 1.0f};
  ImageRGBA8 image = errorHeatmap(map);
  EXPECT_EQ(image.width, 160);  // padded to fit the legend
  EXPECT_EQ(image.height, 2 + 32);
  auto pixel = [&](int x, int y) { return &image.pixels[(static_cast<size_t>(y) * image.width + x) * 4]; };
  glm::vec3 half = errorColorMap(0.5f);
  EXPECT_EQ(pixel(2, 0)[0], static_cast<uint8_t>(std::lround(half.x * 255)));
  EXPECT_EQ(pixel(2, 0)[2], static_cast<uint8_t>(std::lround(half.z * 255)));
  // The legend bar, 3 pixels below the map: dark at its left end, bright at its right.
  EXPECT_LT(pixel(9, 2 + 6)[0], 40);
  EXPECT_GT(pixel(150, 2 + 6)[1], 200);
}

// Runs the lucent executable; returns (exit status, stdout, stderr).
struct CommandResult {
  int status;
  std::string out, err;
};
CommandResult runLucent(const std::string& arguments, const std::filesystem::path& dir) {
  std::string command = std::string(LUCENT_COMMAND) + " " + arguments + " >" + (dir / "stdout.txt").string() + " 2>" +
                        (dir / "stderr.txt").string();
  int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(dir / "stdout.txt"), readFile(dir / "stderr.txt")};
}

TEST(Metrics, CompareCommand) {
  auto dir = test::scratchDir("compare_cli");
  ImageRGBA32F reference = hdrImage(24, 16, 5);
  writeExr(dir / "ref.exr", reference);
  writeExr(dir / "test.exr", transformed(reference, 1.3f, 0.0f));
  writeExr(dir / "small.exr", constantImage(12, 16, 1, 1, 1));

  CommandResult run =
      runLucent("compare " + (dir / "test.exr").string() + " " + (dir / "ref.exr").string() + " --heatmap " +
                    (dir / "heat.png").string() + " --json " + (dir / "metrics.json").string(),
                dir);
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* line : {"LDR-FLIP", "HDR-FLIP", "relMSE", "SMAPE", "bias", "PSNR", "SSIM"})
    EXPECT_NE(run.out.find(line), std::string::npos) << line << "\n" << run.out;
  nlohmann::json doc = nlohmann::json::parse(readFile(dir / "metrics.json"));
  EXPECT_EQ(doc["width"], 24);
  EXPECT_NEAR(doc["bias"].get<double>(), 0.3, 1e-3);  // EXR half floats: relative error 2^-11
  EXPECT_GT(doc["ldrFlip"]["mean"].get<double>(), 0.0);
  EXPECT_GT(doc["hdrFlip"]["mean"].get<double>(), 0.0);
  EXPECT_GE(doc["hdrFlip"]["exposures"].get<int>(), 2);
  for (const char* key : {"relMse", "smape", "psnr", "ssim"}) EXPECT_TRUE(doc[key].is_number()) << key;
  ImageRGBA8 heat = readPng(dir / "heat.png");
  EXPECT_EQ(heat.width, 160);
  EXPECT_EQ(heat.height, 16 + 32);

  CommandResult same = runLucent("compare " + (dir / "ref.exr").string() + " " + (dir / "ref.exr").string() +
                                     " --json " + (dir / "same.json").string(),
                                 dir);
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_NE(same.out.find("PSNR       inf"), std::string::npos) << same.out;
  EXPECT_TRUE(nlohmann::json::parse(readFile(dir / "same.json"))["psnr"].is_null());

  CommandResult mismatch = runLucent("compare " + (dir / "small.exr").string() + " " + (dir / "ref.exr").string(), dir);
  EXPECT_EQ(mismatch.status, 1);
  EXPECT_EQ(std::count(mismatch.err.begin(), mismatch.err.end(), '\n'), 1) << mismatch.err;
  EXPECT_NE(mismatch.err.find((dir / "small.exr").string() + " is 12x16 but " + (dir / "ref.exr").string()),
            std::string::npos)
      << mismatch.err;

  CommandResult missing = runLucent("compare " + (dir / "absent.exr").string() + " " + (dir / "ref.exr").string(), dir);
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_NE(missing.err.find((dir / "absent.exr").string() + ": file not found"), std::string::npos) << missing.err;

  EXPECT_EQ(runLucent("compare " + (dir / "ref.exr").string(), dir).status, 2);
  EXPECT_EQ(runLucent("compare a.exr b.exr --heatmap out.jpg", dir).status, 2);
}

}  // namespace
}  // namespace lucent
