// Image error metrics for comparing a rendered frame (test) with a reference: LDR-FLIP (Andersson et al., "FLIP: A
// Difference Evaluator for Alternating Images", HPG 2020), HDR-FLIP (Andersson et al., "Visualizing Errors in
// Rendered High Dynamic Range Images", Eurographics 2021 short papers), relMSE, SMAPE, signed bias, PSNR and SSIM
// (Wang et al. 2004), and a colour-mapped heat map of a per-pixel error. docs/ACCURACY.md ("Metrics") states every
// formula and constant. All inputs are linear RGB(A) float images, row 0 at the top; alpha is ignored.
#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scene/image_io.h"

namespace lucent {

// The paper's default viewing condition: a 0.7 m wide 4K monitor seen from 0.7 m.
inline constexpr float kFlipDefaultPixelsPerDegree = 67.0f;

// A per-pixel error (row 0 at the top) and its mean over all pixels.
struct ErrorMap {
  int width = 0, height = 0;
  std::vector<float> values;
  float mean = 0.0f;
  float min = 0.0f, max = 0.0f;
};

// ---- Tone mapping shared by LDR-FLIP, PSNR and SSIM ----------------------------------------------------------------
// The LDR operator: display = srgbEncode(clamp(2^exposureEV * linear, 0, 1)) per channel. A PNG read and linearised
// comes back unchanged (at exposure 0), so LDR-FLIP of two PNGs is the paper's LDR-FLIP of those PNGs.
ImageRGBA32F toneMapClampSrgb(const ImageRGBA32F& linear, float exposureEV);
// The tone mapper HDR-FLIP uses: Narkowicz's ACES fit applied to 0.6 x, clamped to [0, 1] (linear output).
float acesToneMap(float x);

// ---- FLIP
// ------------------------------------------------------------------------------------------------------------
enum class CsfChannel { Achromatic, RedGreen, BlueYellow };
// The paper's contrast sensitivity filter for one channel of YCxCz as an explicit (2r+1)^2 kernel, row-major,
// normalised to sum 1: s(x) = sum_i a_i sqrt(pi / b_i) exp(-pi^2 |x|^2 / b_i), x in degrees (pixel * 1 / ppd), with
// r = ceil(3 sqrt(b_max / (2 pi^2)) ppd) shared by all channels. The filtering itself runs separably; tests check
// the two agree.
std::vector<float> flipCsfKernel(CsfChannel channel, float pixelsPerDegree, int& radius);
// Filters one plane (width * height floats, row-major) with that kernel, separably, edges clamped.
std::vector<float> flipCsfFilter(const std::vector<float>& plane, int width, int height, CsfChannel channel,
                                 float pixelsPerDegree);
// The 1D factor of the feature detectors along x (the y factor is a normalised Gaussian): the first (edges) or
// second (points) derivative of a Gaussian of sigma = 0.5 * 0.082 deg * ppd pixels, radius ceil(3 sigma), its
// positive weights scaled to sum 1 and its negative weights to sum -1.
std::vector<float> flipFeatureKernel(bool points, float pixelsPerDegree);
std::vector<float> flipFeatureGaussian(float pixelsPerDegree);  // the normalised Gaussian factor (sum 1)
// The paper's colour error normaliser: HyAB distance between Hunt-adjusted L*a*b* green and blue, to the power 0.7.
float flipMaxColorDifference();

// LDR-FLIP of two display-encoded (sRGB, [0, 1]) images of equal size; NaN/Inf must already be removed.
ErrorMap flipOnDisplayImages(const ImageRGBA32F& testSrgb, const ImageRGBA32F& referenceSrgb,
                             float pixelsPerDegree = kFlipDefaultPixelsPerDegree);
// The colour and feature parts of the same pipeline, per pixel (for tests of their separate properties).
ErrorMap flipColorError(const ImageRGBA32F& testSrgb, const ImageRGBA32F& referenceSrgb, float pixelsPerDegree);
ErrorMap flipFeatureError(const ImageRGBA32F& testSrgb, const ImageRGBA32F& referenceSrgb, float pixelsPerDegree);
// LDR-FLIP of two linear HDR images, both tone-mapped by toneMapClampSrgb at `exposureEV`.
ErrorMap ldrFlip(const ImageRGBA32F& test, const ImageRGBA32F& reference, float exposureEV = 0.0f,
                 float pixelsPerDegree = kFlipDefaultPixelsPerDegree);

struct HdrFlipExposures {
  float start = 0.0f, stop = 0.0f;  // in stops (the image is scaled by 2^exposure before tone mapping)
  int count = 2;
};
// The paper's automatic range: start maps the reference's largest luminance, stop its median luminance, to the
// ACES input whose output is 0.85; count = max(2, ceil(stop - start)). A median below 2^-20 of the maximum is raised
// to it (at most 20 stops: renders that are mostly black would otherwise ask for unbounded exposures); an all-black
// reference gives start = stop = 0.
HdrFlipExposures hdrFlipExposureRange(const ImageRGBA32F& reference);
struct HdrFlipResult {
  ErrorMap map;  // per pixel, the maximum LDR-FLIP over the exposures
  HdrFlipExposures exposures;
};
HdrFlipResult hdrFlip(const ImageRGBA32F& test, const ImageRGBA32F& reference,
                      float pixelsPerDegree = kFlipDefaultPixelsPerDegree);

// ---- Radiometric metrics (on linear images) -------------------------------------------------------------------------
float luminance(const float* rgb);                      // Rec. 709 / sRGB Y: 0.2126 R + 0.7152 G + 0.0722 B
double meanLuminance(const ImageRGBA32F& image);        // over all pixels
inline constexpr double kReferenceMeanEpsilon = 1e-12;  // below it the reference counts as black: no normalising
inline constexpr double kRelMseEpsilon = 0.01;          // relMSE = mean (t - r)^2 / (r^2 + eps), after normalising
inline constexpr double kSmapeEpsilon = 0.01;           // SMAPE = mean |t - r| / (|t| + |r| + eps), after normalising
double relMse(const ImageRGBA32F& test, const ImageRGBA32F& reference);
double smape(const ImageRGBA32F& test, const ImageRGBA32F& reference);
// (mean luminance of test - of reference) / mean luminance of reference; the plain difference if the reference is
// black.
double relativeBias(const ImageRGBA32F& test, const ImageRGBA32F& reference);

// ---- Display metrics (on display-encoded images in [0, 1]) ----------------------------------------------------------
// 10 log10(1 / MSE) over RGB; +infinity for identical images.
double psnr(const ImageRGBA32F& testDisplay, const ImageRGBA32F& referenceDisplay);
// Mean SSIM of the luma 0.2126 R' + 0.7152 G' + 0.0722 B' with an 11x11 Gaussian window (sigma 1.5), K1 = 0.01,
// K2 = 0.03, L = 1; at the borders the window is cut to the image and renormalised, so every pixel has a value.
double ssim(const ImageRGBA32F& testDisplay, const ImageRGBA32F& referenceDisplay);

// ---- Everything at once
// -----------------------------------------------------------------------------------------------
struct CompareOptions {
  float exposureEV = 0.0f;  // of the LDR tone mapping used by LDR-FLIP, PSNR and SSIM
  float pixelsPerDegree = kFlipDefaultPixelsPerDegree;
  bool hdrFlip = true;  // HDR-FLIP costs one LDR-FLIP per exposure
};
struct ImageComparison {
  int width = 0, height = 0;
  ErrorMap ldrFlip;
  std::optional<HdrFlipResult> hdrFlip;
  double relMse = 0, smape = 0, bias = 0, psnr = 0, ssim = 0;
  double testMeanLuminance = 0, referenceMeanLuminance = 0;
  bool normalised = true;  // false when the reference is black (relMSE and SMAPE then use the raw values)
  int testNonFinite = 0, referenceNonFinite = 0;  // pixels with a NaN or infinite channel (replaced, see below)
};
// Throws Error naming both images if their sizes differ. Non-finite channels are replaced before any metric: NaN by
// 0, +-Inf by +-65504 (the largest half float, what an EXR can hold), and counted.
ImageComparison compareImages(const ImageRGBA32F& test, const ImageRGBA32F& reference, const std::string& testName,
                              const std::string& referenceName, const CompareOptions& options = {});
int replaceNonFinite(ImageRGBA32F& image);  // returns the number of pixels that had a non-finite channel

// ---- Heat map
// --------------------------------------------------------------------------------------------------------- A
// magma-like colour map: piecewise linear through 9 control points from near-black violet through red and orange to
// pale yellow; t is clamped to [0, 1]. Returns display (sRGB-encoded) values in [0, 1].
glm::vec3 errorColorMap(float t);
// The error (0..1 mapped to the colour map) with a legend strip below it: a gradient bar from 0 to 1 with ticks every
// 0.25 labelled 0, .5 and 1, white markers at the map's min and max and a cyan one at its mean, and a line of text
// "MIN x MAX y MEAN z" in a 3x5 pixel font. The picture is at least 160 pixels wide (padded black on the right).
ImageRGBA8 errorHeatmap(const ErrorMap& error);

}  // namespace lucent
