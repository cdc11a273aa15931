// lucent compare: image error metrics of a test image against a reference (engine/metrics/image_metrics.h), one line
// per metric, optionally a FLIP heat map and a JSON record.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "core/error.h"
#include "metrics/image_metrics.h"
#include "scene/image_io.h"

namespace lucent::app {

static const char* kCompareHelp = R"(usage: lucent compare TEST REF [OPTIONS]

Compares TEST with the reference REF (both .exr, linear, or .png, sRGB: linearised on reading; the same size)
and prints one line per metric (docs/ACCURACY.md, "Metrics", defines each):
  LDR-FLIP   mean FLIP (HPG 2020) of both images tone-mapped as sRGB(clamp(2^EV x, 0, 1))
  HDR-FLIP   mean HDR-FLIP (EG 2021): per pixel the largest LDR-FLIP over ACES-tone-mapped exposures
  relMSE     mean (t - r)^2 / (r^2 + 0.01) over RGB, both images divided by REF's mean luminance
  SMAPE      mean |t - r| / (|t| + |r| + 0.01) over RGB, after the same normalisation
  bias       (mean luminance of TEST - of REF) / mean luminance of REF
  PSNR, SSIM on the tone-mapped sRGB images (SSIM on their luma, 11x11 Gaussian window, sigma 1.5)
NaN and infinite pixels are counted and replaced (NaN by 0, Inf by 65504) before anything is measured.

options:
  --heatmap FILE.png   write the per-pixel FLIP error, colour-mapped, with a legend (0..1, min, max, mean)
  --map hdr|ldr        which FLIP the heat map shows (default: hdr if either input is an EXR, else ldr)
  --json FILE.json     write every metric and the parameters used as JSON (PSNR of identical images is null)
  --exposure EV        exposure of the LDR tone mapping in stops (default 0)
  --ppd N              FLIP's pixels per degree of visual angle (default 67: a 0.7 m 4K monitor at 0.7 m)
  --no-hdr-flip        skip HDR-FLIP (it costs one LDR-FLIP per exposure)
)";

namespace {

float floatValue(Args& args, const std::string& name, float min, float max, float fallback) {
  auto text = args.value(name);
  if (!text) return fallback;
  float result = 0.0f;
  auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), result);
  if (error != std::errc() || end != text->data() + text->size() || !(result >= min && result <= max))
    throw UsageError{fmt::format("{} must be a number in [{}, {}], not '{}'", name, min, max, *text)};
  return result;
}

bool isExr(const std::filesystem::path& path) { return path.extension() == ".exr" || path.extension() == ".EXR"; }

ImageRGBA32F readLinear(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) fail("{}: file not found", path.string());
  if (isExr(path)) return readExr(path);
  std::string extension = path.extension().string();
  if (extension != ".png" && extension != ".PNG") fail("{}: not an .exr or .png image", path.string());
  ImageRGBA8 png = readPng(path);
  ImageRGBA32F image{png.width, png.height, std::vector<float>(png.pixels.size())};
  for (size_t i = 0; i < png.pixels.size(); ++i)
    image.pixels[i] = i % 4 == 3 ? png.pixels[i] / 255.0f : srgbDecode(png.pixels[i] / 255.0f);
  return image;
}

nlohmann::json mapJson(const ErrorMap& map) { return {{"mean", map.mean}, {"min", map.min}, {"max", map.max}}; }

}  // namespace

int runCompare(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::fputs(kCompareHelp, stdout);
    return 0;
  }
  auto heatmapPath = args.value("--heatmap");
  auto jsonPath = args.value("--json");
  auto mapChoice = args.value("--map");
  CompareOptions options;
  options.exposureEV = floatValue(args, "--exposure", -64.0f, 64.0f, 0.0f);
  options.pixelsPerDegree = floatValue(args, "--ppd", 1.0f, 1000.0f, kFlipDefaultPixelsPerDegree);
  options.hdrFlip = !args.flag("--no-hdr-flip");
  std::vector<std::string> positional = args.positional();
  if (positional.size() != 2) throw UsageError{"expected two images, TEST and REF"};
  if (heatmapPath && std::filesystem::path(*heatmapPath).extension() != ".png")
    throw UsageError{"--heatmap must name a .png file"};
  if (mapChoice && *mapChoice != "hdr" && *mapChoice != "ldr") throw UsageError{"--map must be hdr or ldr"};
  bool anyExr = isExr(positional[0]) || isExr(positional[1]);
  bool heatmapHdr = mapChoice ? *mapChoice == "hdr" : anyExr;
  if (heatmapHdr && !options.hdrFlip && heatmapPath) throw UsageError{"--map hdr needs HDR-FLIP (drop --no-hdr-flip)"};

  const std::string& testName = positional[0];
  const std::string& referenceName = positional[1];
  ImageRGBA32F test = readLinear(testName);
  ImageRGBA32F reference = readLinear(referenceName);
  ImageComparison result = compareImages(test, reference, testName, referenceName, options);

  for (auto [name, count] :
       {std::pair{testName, result.testNonFinite}, std::pair{referenceName, result.referenceNonFinite}})
    if (count > 0)
      std::fprintf(stderr, "lucent compare: warning: %s has %d pixels with NaN or Inf (NaN read as 0, Inf as 65504)\n",
                   name.c_str(), count);
  std::printf("images     %s vs reference %s, %dx%d\n", testName.c_str(), referenceName.c_str(), result.width,
              result.height);
  std::printf("LDR-FLIP   %.6f  (mean; max %.4f; sRGB(clamp(2^%g x)), %g ppd)\n", result.ldrFlip.mean,
              result.ldrFlip.max, options.exposureEV, options.pixelsPerDegree);
  if (result.hdrFlip)
    std::printf("HDR-FLIP   %.6f  (mean; max %.4f; ACES, %d exposures from %.3f to %.3f stops)\n",
                result.hdrFlip->map.mean, result.hdrFlip->map.max, result.hdrFlip->exposures.count,
                result.hdrFlip->exposures.start, result.hdrFlip->exposures.stop);
  const char* normalisedNote = result.normalised ? "" : "  (reference is black: not normalised)";
  std::printf("relMSE     %.6g%s\n", result.relMse, normalisedNote);
  std::printf("SMAPE      %.6g%s\n", result.smape, normalisedNote);
  if (result.normalised)
    std::printf("bias       %+.4f%%  (mean luminance %.6g vs %.6g)\n", 100.0 * result.bias, result.testMeanLuminance,
                result.referenceMeanLuminance);
  else  // relative to nothing: the plain difference of mean luminances
    std::printf("bias       %+.6g  (absolute: the reference is black; mean luminance %.6g vs %.6g)\n", result.bias,
                result.testMeanLuminance, result.referenceMeanLuminance);
  if (std::isinf(result.psnr))
    std::printf("PSNR       inf dB  (identical after tone mapping)\n");
  else
    std::printf("PSNR       %.3f dB\n", result.psnr);
  std::printf("SSIM       %.6f\n", result.ssim);

  if (heatmapPath) {
    const ErrorMap& map = heatmapHdr ? result.hdrFlip->map : result.ldrFlip;
    writePng(*heatmapPath, errorHeatmap(map));
    std::printf("heat map   %s (%s)\n", heatmapPath->c_str(), heatmapHdr ? "HDR-FLIP" : "LDR-FLIP");
  }
  if (jsonPath) {
    nlohmann::json doc = {
        {"test", testName},
        {"reference", referenceName},
        {"width", result.width},
        {"height", result.height},
        {"pixelsPerDegree", options.pixelsPerDegree},
        {"exposureEV", options.exposureEV},
        {"ldrFlip", mapJson(result.ldrFlip)},
        {"relMse", result.relMse},
        {"smape", result.smape},
        {"bias", result.bias},
        {"psnr", std::isinf(result.psnr) ? nlohmann::json(nullptr) : nlohmann::json(result.psnr)},
        {"ssim", result.ssim},
        {"normalised", result.normalised},
        {"meanLuminance", {{"test", result.testMeanLuminance}, {"reference", result.referenceMeanLuminance}}},
        {"nonFinitePixels", {{"test", result.testNonFinite}, {"reference", result.referenceNonFinite}}}};
    doc["ldrFlip"]["toneMap"] = "srgb(clamp(2^exposureEV * x, 0, 1))";
    if (result.hdrFlip) {
      doc["hdrFlip"] = mapJson(result.hdrFlip->map);
      doc["hdrFlip"]["toneMap"] = "aces";
      doc["hdrFlip"]["startExposure"] = result.hdrFlip->exposures.start;
      doc["hdrFlip"]["stopExposure"] = result.hdrFlip->exposures.stop;
      doc["hdrFlip"]["exposures"] = result.hdrFlip->exposures.count;
    }
    std::ofstream out(*jsonPath);
    out << doc.dump(2) << "\n";
    if (!out) fail("{}: cannot write", *jsonPath);
    std::printf("json       %s\n", jsonPath->c_str());
  }
  return 0;
}

}  // namespace lucent::app
