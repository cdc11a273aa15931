// FLIP and HDR-FLIP written from the papers (see image_metrics.h); the other metrics from their usual definitions.
// Images are processed as planes of floats; every filter is separable and clamps to the edge.
#include "metrics/image_metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "core/error.h"

namespace lucent {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kHalfMax = 65504.0f;

// The FLIP paper's constants.
constexpr float kColorExponent = 0.7f;      // q_c
constexpr float kColorCutoff = 0.4f;        // p_c
constexpr float kColorCutoffMap = 0.95f;    // p_t
constexpr float kFeatureExponent = 0.5f;    // q_f
constexpr float kFeatureWidthDeg = 0.082f;  // w
// HDR-FLIP: the tone-mapped value that the brightest (start) and the median (stop) luminance are exposed to.
constexpr float kHdrFlipTarget = 0.85f;
constexpr float kHdrFlipMaxStops = 20.0f;

float sane(float v) {
  if (std::isnan(v)) return 0.0f;
  return std::clamp(v, -kHalfMax, kHalfMax);
}

// Runs fn(begin, end) over [0, count) split across the cores; small jobs stay on this thread.
template <class Fn>
void parallelFor(int count, int workPerItem, Fn&& fn) {
  unsigned cores = std::max(1u, std::min(std::thread::hardware_concurrency(), 32u));
  int threads = static_cast<int>(std::min<long long>(cores, static_cast<long long>(count) * workPerItem / 65536 + 1));
  threads = std::min(threads, count);
  if (threads <= 1) {
    fn(0, count);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back([&, t] { fn(count * t / threads, count * (t + 1) / threads); });
  for (std::thread& thread : pool) thread.join();
}

// Calls fn(i) for every pixel index i in [0, count), in blocks spread across the cores.
template <class Fn>
void forEachPixel(size_t count, Fn&& fn) {
  constexpr size_t kBlock = 4096;
  parallelFor(static_cast<int>((count + kBlock - 1) / kBlock), static_cast<int>(kBlock) * 16, [&](int b0, int b1) {
    for (size_t i = b0 * kBlock, end = std::min(count, b1 * kBlock); i < end; ++i) fn(i);
  });
}

struct Plane {
  int width = 0, height = 0;
  std::vector<float> v;
  Plane() = default;
  Plane(int w, int h) : width(w), height(h), v(static_cast<size_t>(w) * h, 0.0f) {}
  float& at(int x, int y) { return v[static_cast<size_t>(y) * width + x]; }
  float at(int x, int y) const { return v[static_cast<size_t>(y) * width + x]; }
};

// out = kernelY (vertical) * (kernelX (horizontal) * in), both kernels of odd length centred, edges clamped.
Plane convolveSeparable(const Plane& in, const std::vector<float>& kernelX, const std::vector<float>& kernelY) {
  int w = in.width, h = in.height;
  int rx = static_cast<int>(kernelX.size()) / 2, ry = static_cast<int>(kernelY.size()) / 2;
  Plane rows(w, h), out(w, h);
  parallelFor(h, w * static_cast<int>(kernelX.size()), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = &in.v[static_cast<size_t>(y) * w];
      float* dst = &rows.v[static_cast<size_t>(y) * w];
      for (int x = 0; x < w; ++x) {
        float sum = 0.0f;
        if (x >= rx && x + rx < w) {
          for (int k = -rx; k <= rx; ++k) sum += kernelX[k + rx] * src[x + k];
        } else {
          for (int k = -rx; k <= rx; ++k) sum += kernelX[k + rx] * src[std::clamp(x + k, 0, w - 1)];
        }
        dst[x] = sum;
      }
    }
  });
  parallelFor(h, w * static_cast<int>(kernelY.size()), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* dst = &out.v[static_cast<size_t>(y) * w];
      for (int k = -ry; k <= ry; ++k) {
        const float* src = &rows.v[static_cast<size_t>(std::clamp(y + k, 0, h - 1)) * w];
        float weight = kernelY[k + ry];
        for (int x = 0; x < w; ++x) dst[x] += weight * src[x];
      }
    }
  });
  return out;
}

void requireSameSize(const ImageRGBA32F& test, const ImageRGBA32F& reference, const std::string& testName,
                     const std::string& referenceName) {
  LUCENT_ASSERT(test.pixels.size() == static_cast<size_t>(test.width) * test.height * 4);
  LUCENT_ASSERT(reference.pixels.size() == static_cast<size_t>(reference.width) * reference.height * 4);
  if (test.width != reference.width || test.height != reference.height)
    fail("{} is {}x{} but {} is {}x{}: images to compare must be the same size", testName, test.width, test.height,
         referenceName, reference.width, reference.height);
  if (test.width <= 0 || test.height <= 0) fail("{} and {} are empty images", testName, referenceName);
}

size_t pixelCount(const ImageRGBA32F& image) { return static_cast<size_t>(image.width) * image.height; }

void finishStats(ErrorMap& map) {
  double sum = 0.0;
  map.min = map.values.empty() ? 0.0f : std::numeric_limits<float>::max();
  map.max = 0.0f;
  for (float v : map.values) {
    sum += v;
    map.min = std::min(map.min, v);
    map.max = std::max(map.max, v);
  }
  map.mean = map.values.empty() ? 0.0f : static_cast<float>(sum / static_cast<double>(map.values.size()));
}

// ---- Colour spaces -----------------------------------------------------------------------------------------------
// Linear sRGB primaries, D65 white (IEC 61966-2-1).
constexpr float kRgbToXyz[3][3] = {
    {0.4124564f, 0.3575761f, 0.1804375f}, {0.2126729f, 0.7151522f, 0.0721750f}, {0.0193339f, 0.1191920f, 0.9503041f}};
constexpr float kXyzToRgb[3][3] = {{3.2404542f, -1.5371385f, -0.4985314f},
                                   {-0.9692660f, 1.8760108f, 0.0415560f},
                                   {0.0556434f, -0.2040259f, 1.0572252f}};
// The white point is the XYZ of linear RGB (1, 1, 1), so white is exactly L* = 100, a* = b* = 0.
constexpr float kWhite[3] = {kRgbToXyz[0][0] + kRgbToXyz[0][1] + kRgbToXyz[0][2],
                             kRgbToXyz[1][0] + kRgbToXyz[1][1] + kRgbToXyz[1][2],
                             kRgbToXyz[2][0] + kRgbToXyz[2][1] + kRgbToXyz[2][2]};

std::array<float, 3> multiply(const float (&m)[3][3], const std::array<float, 3>& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// XYZ -> YCxCz, the linearised CIELAB opponent space FLIP filters in (Zhang & Wandell's S-CIELAB).
std::array<float, 3> xyzToYcxcz(const std::array<float, 3>& xyz) {
  float x = xyz[0] / kWhite[0], y = xyz[1] / kWhite[1], z = xyz[2] / kWhite[2];
  return {116.0f * y - 16.0f, 500.0f * (x - y), 200.0f * (y - z)};
}
std::array<float, 3> ycxczToXyz(const std::array<float, 3>& ycc) {
  float y = (ycc[0] + 16.0f) / 116.0f;
  float x = ycc[1] / 500.0f + y;
  float z = y - ycc[2] / 200.0f;
  return {x * kWhite[0], y * kWhite[1], z * kWhite[2]};
}

float labF(float t) {
  constexpr float delta = 6.0f / 29.0f;
  return t > delta * delta * delta ? std::cbrt(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f;
}
std::array<float, 3> xyzToLab(const std::array<float, 3>& xyz) {
  float fx = labF(xyz[0] / kWhite[0]), fy = labF(xyz[1] / kWhite[1]), fz = labF(xyz[2] / kWhite[2]);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}
// The Hunt effect: chroma grows with luminance, so a* and b* are scaled by L* / 100.
std::array<float, 3> huntLabFromLinear(const std::array<float, 3>& rgb) {
  std::array<float, 3> lab = xyzToLab(multiply(kRgbToXyz, rgb));
  return {lab[0], 0.01f * lab[0] * lab[1], 0.01f * lab[0] * lab[2]};
}
float hyab(const std::array<float, 3>& p, const std::array<float, 3>& q) {
  float da = p[1] - q[1], db = p[2] - q[2];
  return std::abs(p[0] - q[0]) + std::sqrt(da * da + db * db);
}

// ---- CSF --------------------------------------------------------------------------------------------------------
struct CsfParameters {
  float a1, b1, a2, b2;
};
// The paper's fitted Gaussian sums (a2 = 0: a single Gaussian for the achromatic and red-green channels).
CsfParameters csfParameters(CsfChannel channel) {
  switch (channel) {
    case CsfChannel::Achromatic:
      return {1.0f, 0.0047f, 0.0f, 1e-5f};
    case CsfChannel::RedGreen:
      return {1.0f, 0.0053f, 0.0f, 1e-5f};
    case CsfChannel::BlueYellow:
      return {34.1f, 0.04f, 13.5f, 0.025f};
  }
  return {};
}
constexpr float kCsfLargestB = 0.04f;

int csfRadius(float ppd) {
  return static_cast<int>(std::ceil(3.0f * std::sqrt(kCsfLargestB / (2.0f * kPi * kPi)) * ppd));
}

// The CSF as up to two separable terms: kernel = sum_i weight_i * g_i(x) g_i(y), each g_i summing to 1.
struct SeparableCsf {
  std::vector<std::vector<float>> gaussians;
  std::vector<float> weights;
};
SeparableCsf separableCsf(CsfChannel channel, float ppd) {
  CsfParameters p = csfParameters(channel);
  int r = csfRadius(ppd);
  float delta = 1.0f / ppd;  // degrees per pixel
  SeparableCsf csf;
  double total = 0.0;
  for (auto [a, b] : {std::pair{p.a1, p.b1}, std::pair{p.a2, p.b2}}) {
    if (a == 0.0f) continue;
    std::vector<float> g(2 * r + 1);
    double sum = 0.0;
    for (int i = -r; i <= r; ++i) {
      float x = static_cast<float>(i) * delta;
      g[i + r] = std::exp(-kPi * kPi * x * x / b);
      sum += g[i + r];
    }
    for (float& v : g) v = static_cast<float>(v / sum);
    double weight = a * std::sqrt(kPi / b) * sum * sum;  // the 2D term's unnormalised total
    total += weight;
    csf.gaussians.push_back(std::move(g));
    csf.weights.push_back(static_cast<float>(weight));
  }
  for (float& w : csf.weights) w = static_cast<float>(w / total);
  return csf;
}

Plane applyCsf(const Plane& in, const SeparableCsf& csf) {
  Plane out(in.width, in.height);
  for (size_t i = 0; i < csf.gaussians.size(); ++i) {
    Plane term = convolveSeparable(in, csf.gaussians[i], csf.gaussians[i]);
    for (size_t k = 0; k < out.v.size(); ++k) out.v[k] += csf.weights[i] * term.v[k];
  }
  return out;
}

// ---- FLIP on linear display RGB in [0, 1] ---------------------------------------------------------------------------
struct LinearRgb {
  Plane r, g, b;
};

LinearRgb linearFromDisplay(const ImageRGBA32F& srgb) {
  LinearRgb out{Plane(srgb.width, srgb.height), Plane(srgb.width, srgb.height), Plane(srgb.width, srgb.height)};
  forEachPixel(pixelCount(srgb), [&](size_t i) {
    out.r.v[i] = srgbDecode(sane(srgb.pixels[i * 4 + 0]));
    out.g.v[i] = srgbDecode(sane(srgb.pixels[i * 4 + 1]));
    out.b.v[i] = srgbDecode(sane(srgb.pixels[i * 4 + 2]));
  });
  return out;
}

struct FlipParts {
  Plane color;    // Delta E_c in [0, 1]
  Plane feature;  // Delta E_f in [0, 1]
};

// Hunt-adjusted L*a*b* of the CSF-filtered image, and its normalised achromatic channel Y / Y_n (unfiltered).
struct Perceived {
  Plane l, a, b;
  Plane luminance;
};
Perceived perceive(const LinearRgb& rgb, float ppd) {
  int w = rgb.r.width, h = rgb.r.height;
  Plane y(w, h), cx(w, h), cz(w, h);
  forEachPixel(y.v.size(), [&](size_t i) {
    std::array<float, 3> ycc = xyzToYcxcz(multiply(kRgbToXyz, {rgb.r.v[i], rgb.g.v[i], rgb.b.v[i]}));
    y.v[i] = ycc[0];
    cx.v[i] = ycc[1];
    cz.v[i] = ycc[2];
  });
  Perceived out;
  out.luminance = Plane(w, h);
  for (size_t i = 0; i < y.v.size(); ++i) out.luminance.v[i] = (y.v[i] + 16.0f) / 116.0f;
  Plane fy = applyCsf(y, separableCsf(CsfChannel::Achromatic, ppd));
  Plane fcx = applyCsf(cx, separableCsf(CsfChannel::RedGreen, ppd));
  Plane fcz = applyCsf(cz, separableCsf(CsfChannel::BlueYellow, ppd));
  out.l = Plane(w, h);
  out.a = Plane(w, h);
  out.b = Plane(w, h);
  forEachPixel(y.v.size(), [&](size_t i) {
    // Filtering can leave the gamut: back to linear RGB, clamped, before L*a*b*.
    std::array<float, 3> linear = multiply(kXyzToRgb, ycxczToXyz({fy.v[i], fcx.v[i], fcz.v[i]}));
    for (float& c : linear) c = std::clamp(c, 0.0f, 1.0f);
    std::array<float, 3> lab = huntLabFromLinear(linear);
    out.l.v[i] = lab[0];
    out.a.v[i] = lab[1];
    out.b.v[i] = lab[2];
  });
  return out;
}

struct Features {
  Plane edges, points;  // gradient magnitudes of the edge and point detectors
};
Features detectFeatures(const Plane& luminance, float ppd) {
  std::vector<float> gauss = flipFeatureGaussian(ppd);
  std::vector<float> edge = flipFeatureKernel(false, ppd);
  std::vector<float> point = flipFeatureKernel(true, ppd);
  Plane ex = convolveSeparable(luminance, edge, gauss), ey = convolveSeparable(luminance, gauss, edge);
  Plane px = convolveSeparable(luminance, point, gauss), py = convolveSeparable(luminance, gauss, point);
  Features out{Plane(luminance.width, luminance.height), Plane(luminance.width, luminance.height)};
  forEachPixel(luminance.v.size(), [&](size_t i) {
    out.edges.v[i] = std::hypot(ex.v[i], ey.v[i]);
    out.points.v[i] = std::hypot(px.v[i], py.v[i]);
  });
  return out;
}

float remapColorError(float hyabDistance, float maxDifference) {
  float e = std::pow(hyabDistance, kColorExponent);
  float cutoff = kColorCutoff * maxDifference;
  float mapped = e < cutoff ? kColorCutoffMap * e / cutoff
                            : kColorCutoffMap + (e - cutoff) / (maxDifference - cutoff) * (1.0f - kColorCutoffMap);
  // Green/blue is the largest difference the paper normalises by; the clamp only guards the unlikely rest.
  return std::min(mapped, 1.0f);
}

FlipParts flipParts(const LinearRgb& test, const LinearRgb& reference, float ppd) {
  LUCENT_ASSERT(ppd > 0.0f);
  Perceived t = perceive(test, ppd), r = perceive(reference, ppd);
  Features ft = detectFeatures(t.luminance, ppd), fr = detectFeatures(r.luminance, ppd);
  float maxDifference = flipMaxColorDifference();
  int w = test.r.width, h = test.r.height;
  FlipParts out{Plane(w, h), Plane(w, h)};
  forEachPixel(out.color.v.size(), [&](size_t i) {
    float distance = hyab({t.l.v[i], t.a.v[i], t.b.v[i]}, {r.l.v[i], r.a.v[i], r.b.v[i]});
    out.color.v[i] = remapColorError(distance, maxDifference);
    float edgeDifference = std::abs(ft.edges.v[i] - fr.edges.v[i]);
    float pointDifference = std::abs(ft.points.v[i] - fr.points.v[i]);
    // Each magnitude is at most sqrt(2) (unit positive and negative kernel weights in x and y).
    float feature = std::max(edgeDifference, pointDifference) / std::numbers::sqrt2_v<float>;
    out.feature.v[i] = std::pow(std::min(feature, 1.0f), kFeatureExponent);
  });
  return out;
}

ErrorMap toErrorMap(Plane plane) {
  ErrorMap map{plane.width, plane.height, std::move(plane.v)};
  finishStats(map);
  return map;
}

ErrorMap combineFlip(const FlipParts& parts) {
  Plane out(parts.color.width, parts.color.height);
  forEachPixel(out.v.size(), [&](size_t i) { out.v[i] = std::pow(parts.color.v[i], 1.0f - parts.feature.v[i]); });
  return toErrorMap(std::move(out));
}

float acesInputFor(float target) {
  // The ACES fit is (k0 x^2 + k1 x) / (k3 x^2 + k4 x + k5); solve fit(x) = target for the positive root.
  constexpr float k0 = 0.6f * 0.6f * 2.51f, k1 = 0.6f * 0.03f, k3 = 0.6f * 0.6f * 2.43f, k4 = 0.6f * 0.59f, k5 = 0.14f;
  float a = k0 - target * k3, b = k1 - target * k4, c = -target * k5;
  return (-b + std::sqrt(b * b - 4.0f * a * c)) / (2.0f * a);
}

}  // namespace

// ---- Public
// -----------------------------------------------------------------------------------------------------------

float acesToneMap(float x) {
  x = std::max(sane(x), 0.0f) * 0.6f;
  float y = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
  return std::clamp(y, 0.0f, 1.0f);
}

ImageRGBA32F toneMapClampSrgb(const ImageRGBA32F& linear, float exposureEV) {
  ImageRGBA32F out{linear.width, linear.height, std::vector<float>(linear.pixels.size())};
  float scale = std::exp2(exposureEV);
  for (size_t i = 0; i < linear.pixels.size(); ++i)
    out.pixels[i] = i % 4 == 3 ? 1.0f : srgbEncode(scale * sane(linear.pixels[i]));
  return out;
}

std::vector<float> flipCsfKernel(CsfChannel channel, float pixelsPerDegree, int& radius) {
  CsfParameters p = csfParameters(channel);
  radius = csfRadius(pixelsPerDegree);
  int size = 2 * radius + 1;
  std::vector<float> kernel(static_cast<size_t>(size) * size);
  double sum = 0.0;
  for (int j = -radius; j <= radius; ++j)
    for (int i = -radius; i <= radius; ++i) {
      float d2 = static_cast<float>(i * i + j * j) / (pixelsPerDegree * pixelsPerDegree);
      float v = p.a1 * std::sqrt(kPi / p.b1) * std::exp(-kPi * kPi * d2 / p.b1) +
                p.a2 * std::sqrt(kPi / p.b2) * std::exp(-kPi * kPi * d2 / p.b2);
      kernel[static_cast<size_t>(j + radius) * size + (i + radius)] = v;
      sum += v;
    }
  for (float& v : kernel) v = static_cast<float>(v / sum);
  return kernel;
}

std::vector<float> flipCsfFilter(const std::vector<float>& plane, int width, int height, CsfChannel channel,
                                 float pixelsPerDegree) {
  LUCENT_ASSERT(plane.size() == static_cast<size_t>(width) * height);
  Plane in(width, height);
  in.v = plane;
  return applyCsf(in, separableCsf(channel, pixelsPerDegree)).v;
}

std::vector<float> flipFeatureGaussian(float pixelsPerDegree) {
  float sigma = 0.5f * kFeatureWidthDeg * pixelsPerDegree;
  int r = static_cast<int>(std::ceil(3.0f * sigma));
  std::vector<float> g(2 * r + 1);
  double sum = 0.0;
  for (int i = -r; i <= r; ++i) sum += g[i + r] = std::exp(-static_cast<float>(i * i) / (2.0f * sigma * sigma));
  for (float& v : g) v = static_cast<float>(v / sum);
  return g;
}

std::vector<float> flipFeatureKernel(bool points, float pixelsPerDegree) {
  float sigma = 0.5f * kFeatureWidthDeg * pixelsPerDegree;
  int r = static_cast<int>(std::ceil(3.0f * sigma));
  std::vector<float> k(2 * r + 1);
  double positive = 0.0, negative = 0.0;
  for (int i = -r; i <= r; ++i) {
    float x = static_cast<float>(i);
    float g = std::exp(-x * x / (2.0f * sigma * sigma));
    float v = points ? (x * x / (sigma * sigma) - 1.0f) * g : -x * g;
    k[i + r] = v;
    (v > 0.0f ? positive : negative) += v;
  }
  for (float& v : k) {
    if (v > 0.0f && positive > 0.0) v = static_cast<float>(v / positive);
    if (v < 0.0f && negative < 0.0) v = static_cast<float>(v / -negative);
  }
  return k;
}

float flipMaxColorDifference() {
  static const float value =
      std::pow(hyab(huntLabFromLinear({0.0f, 1.0f, 0.0f}), huntLabFromLinear({0.0f, 0.0f, 1.0f})), kColorExponent);
  return value;
}

ErrorMap flipOnDisplayImages(const ImageRGBA32F& testSrgb, const ImageRGBA32F& referenceSrgb, float pixelsPerDegree) {
  requireSameSize(testSrgb, referenceSrgb, "test image", "reference image");
  return combineFlip(flipParts(linearFromDisplay(testSrgb), linearFromDisplay(referenceSrgb), pixelsPerDegree));
}

ErrorMap flipColorError(const ImageRGBA32F& testSrgb, const ImageRGBA32F& referenceSrgb, float pixelsPerDegree) {
  requireSameSize(testSrgb, referenceSrgb, "test image", "reference image");
  return toErrorMap(flipParts(linearFromDisplay(testSrgb), linearFromDisplay(referenceSrgb), pixelsPerDegree).color);
}

ErrorMap flipFeatureError(const ImageRGBA32F& testSrgb, const ImageRGBA32F& referenceSrgb, float pixelsPerDegree) {
  requireSameSize(testSrgb, referenceSrgb, "test image", "reference image");
  return toErrorMap(flipParts(linearFromDisplay(testSrgb), linearFromDisplay(referenceSrgb), pixelsPerDegree).feature);
}

ErrorMap ldrFlip(const ImageRGBA32F& test, const ImageRGBA32F& reference, float exposureEV, float pixelsPerDegree) {
  requireSameSize(test, reference, "test image", "reference image");
  return flipOnDisplayImages(toneMapClampSrgb(test, exposureEV), toneMapClampSrgb(reference, exposureEV),
                             pixelsPerDegree);
}

HdrFlipExposures hdrFlipExposureRange(const ImageRGBA32F& reference) {
  std::vector<float> lum(pixelCount(reference));
  for (size_t i = 0; i < lum.size(); ++i) {
    float rgb[3];
    for (int c = 0; c < 3; ++c) rgb[c] = std::max(sane(reference.pixels[i * 4 + c]), 0.0f);
    lum[i] = luminance(rgb);
  }
  HdrFlipExposures range;
  if (lum.empty()) return range;
  float maxLum = *std::max_element(lum.begin(), lum.end());
  if (!(maxLum > 0.0f)) return range;
  auto middle = lum.begin() + static_cast<std::ptrdiff_t>(lum.size() / 2);
  std::nth_element(lum.begin(), middle, lum.end());
  float medianLum = std::max(*middle, maxLum * std::exp2(-kHdrFlipMaxStops));
  float x = acesInputFor(kHdrFlipTarget);
  range.start = std::log2(x / maxLum);
  range.stop = std::log2(x / medianLum);
  range.count = std::max(2, static_cast<int>(std::ceil(range.stop - range.start)));
  return range;
}

HdrFlipResult hdrFlip(const ImageRGBA32F& test, const ImageRGBA32F& reference, float pixelsPerDegree) {
  requireSameSize(test, reference, "test image", "reference image");
  HdrFlipResult result;
  result.exposures = hdrFlipExposureRange(reference);
  const HdrFlipExposures& range = result.exposures;
  int w = test.width, h = test.height;
  Plane maximum(w, h);
  auto toneMap = [&](const ImageRGBA32F& image, float scale) {
    LinearRgb out{Plane(w, h), Plane(w, h), Plane(w, h)};
    forEachPixel(pixelCount(image), [&](size_t i) {
      out.r.v[i] = acesToneMap(scale * sane(image.pixels[i * 4 + 0]));
      out.g.v[i] = acesToneMap(scale * sane(image.pixels[i * 4 + 1]));
      out.b.v[i] = acesToneMap(scale * sane(image.pixels[i * 4 + 2]));
    });
    return out;
  };
  for (int e = 0; e < range.count; ++e) {
    float exposure =
        range.start + (range.stop - range.start) * static_cast<float>(e) / static_cast<float>(range.count - 1);
    float scale = std::exp2(exposure);
    ErrorMap ldr = combineFlip(flipParts(toneMap(test, scale), toneMap(reference, scale), pixelsPerDegree));
    for (size_t i = 0; i < maximum.v.size(); ++i) maximum.v[i] = std::max(maximum.v[i], ldr.values[i]);
  }
  result.map = toErrorMap(std::move(maximum));
  return result;
}

float luminance(const float* rgb) { return 0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2]; }

double meanLuminance(const ImageRGBA32F& image) {
  double sum = 0.0;
  for (size_t i = 0; i < pixelCount(image); ++i) {
    float rgb[3] = {sane(image.pixels[i * 4]), sane(image.pixels[i * 4 + 1]), sane(image.pixels[i * 4 + 2])};
    sum += luminance(rgb);
  }
  return pixelCount(image) ? sum / static_cast<double>(pixelCount(image)) : 0.0;
}

namespace {
// 1 / (reference mean luminance), or 1 when the reference is black.
double normalisation(const ImageRGBA32F& reference) {
  double mean = meanLuminance(reference);
  return mean > kReferenceMeanEpsilon ? 1.0 / mean : 1.0;
}
}  // namespace

double relMse(const ImageRGBA32F& test, const ImageRGBA32F& reference) {
  requireSameSize(test, reference, "test image", "reference image");
  double scale = normalisation(reference), sum = 0.0;
  for (size_t i = 0; i < pixelCount(test); ++i)
    for (int c = 0; c < 3; ++c) {
      double t = scale * sane(test.pixels[i * 4 + c]), r = scale * sane(reference.pixels[i * 4 + c]);
      sum += (t - r) * (t - r) / (r * r + kRelMseEpsilon);
    }
  return sum / (3.0 * static_cast<double>(pixelCount(test)));
}

double smape(const ImageRGBA32F& test, const ImageRGBA32F& reference) {
  requireSameSize(test, reference, "test image", "reference image");
  double scale = normalisation(reference), sum = 0.0;
  for (size_t i = 0; i < pixelCount(test); ++i)
    for (int c = 0; c < 3; ++c) {
      double t = scale * sane(test.pixels[i * 4 + c]), r = scale * sane(reference.pixels[i * 4 + c]);
      sum += std::abs(t - r) / (std::abs(t) + std::abs(r) + kSmapeEpsilon);
    }
  return sum / (3.0 * static_cast<double>(pixelCount(test)));
}

double relativeBias(const ImageRGBA32F& test, const ImageRGBA32F& reference) {
  requireSameSize(test, reference, "test image", "reference image");
  double referenceMean = meanLuminance(reference), difference = meanLuminance(test) - referenceMean;
  return referenceMean > kReferenceMeanEpsilon ? difference / referenceMean : difference;
}

double psnr(const ImageRGBA32F& testDisplay, const ImageRGBA32F& referenceDisplay) {
  requireSameSize(testDisplay, referenceDisplay, "test image", "reference image");
  double sum = 0.0;
  for (size_t i = 0; i < pixelCount(testDisplay); ++i)
    for (int c = 0; c < 3; ++c) {
      double d = static_cast<double>(sane(testDisplay.pixels[i * 4 + c])) - sane(referenceDisplay.pixels[i * 4 + c]);
      sum += d * d;
    }
  double mse = sum / (3.0 * static_cast<double>(pixelCount(testDisplay)));
  return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

double ssim(const ImageRGBA32F& testDisplay, const ImageRGBA32F& referenceDisplay) {
  requireSameSize(testDisplay, referenceDisplay, "test image", "reference image");
  int w = testDisplay.width, h = testDisplay.height;
  constexpr int kRadius = 5;
  constexpr double kSigma = 1.5, kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;
  double g[2 * kRadius + 1];
  for (int i = -kRadius; i <= kRadius; ++i) g[i + kRadius] = std::exp(-i * i / (2.0 * kSigma * kSigma));
  // Five statistics per pixel (x, y, x^2, y^2, xy), filtered with the cut, renormalised window.
  size_t n = pixelCount(testDisplay);
  std::vector<std::array<double, 5>> values(n), rows(n), filtered(n);
  for (size_t i = 0; i < n; ++i) {
    const float* t = &testDisplay.pixels[i * 4];
    const float* r = &referenceDisplay.pixels[i * 4];
    float tt[3] = {sane(t[0]), sane(t[1]), sane(t[2])}, rr[3] = {sane(r[0]), sane(r[1]), sane(r[2])};
    double x = luminance(tt), y = luminance(rr);
    values[i] = {x, y, x * x, y * y, x * y};
  }
  auto filter = [&](const std::vector<std::array<double, 5>>& in, std::vector<std::array<double, 5>>& out,
                    bool vertical) {
    parallelFor(h, w * 60, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          std::array<double, 5> sum{};
          double weight = 0.0;
          for (int k = -kRadius; k <= kRadius; ++k) {
            int sx = vertical ? x : x + k, sy = vertical ? y + k : y;
            if (sx < 0 || sx >= w || sy < 0 || sy >= h) continue;
            const std::array<double, 5>& v = in[static_cast<size_t>(sy) * w + sx];
            for (int s = 0; s < 5; ++s) sum[s] += g[k + kRadius] * v[s];
            weight += g[k + kRadius];
          }
          for (int s = 0; s < 5; ++s) out[static_cast<size_t>(y) * w + x][s] = sum[s] / weight;
        }
    });
  };
  filter(values, rows, false);
  filter(rows, filtered, true);
  double total = 0.0;
  for (const std::array<double, 5>& m : filtered) {
    double mx = m[0], my = m[1];
    double vx = m[2] - mx * mx, vy = m[3] - my * my, cxy = m[4] - mx * my;
    total += ((2.0 * mx * my + kC1) * (2.0 * cxy + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
  }
  return total / static_cast<double>(n);
}

int replaceNonFinite(ImageRGBA32F& image) {
  int count = 0;
  for (size_t i = 0; i < pixelCount(image); ++i) {
    bool bad = false;
    for (int c = 0; c < 4; ++c) {
      float& v = image.pixels[i * 4 + c];
      if (std::isfinite(v)) continue;
      bad = true;
      v = sane(v);
    }
    count += bad;
  }
  return count;
}

ImageComparison compareImages(const ImageRGBA32F& testIn, const ImageRGBA32F& referenceIn, const std::string& testName,
                              const std::string& referenceName, const CompareOptions& options) {
  requireSameSize(testIn, referenceIn, testName, referenceName);
  ImageRGBA32F test = testIn, reference = referenceIn;
  ImageComparison result;
  result.width = test.width;
  result.height = test.height;
  result.testNonFinite = replaceNonFinite(test);
  result.referenceNonFinite = replaceNonFinite(reference);
  result.testMeanLuminance = meanLuminance(test);
  result.referenceMeanLuminance = meanLuminance(reference);
  result.normalised = result.referenceMeanLuminance > kReferenceMeanEpsilon;
  ImageRGBA32F testDisplay = toneMapClampSrgb(test, options.exposureEV);
  ImageRGBA32F referenceDisplay = toneMapClampSrgb(reference, options.exposureEV);
  result.ldrFlip = flipOnDisplayImages(testDisplay, referenceDisplay, options.pixelsPerDegree);
  if (options.hdrFlip) result.hdrFlip = hdrFlip(test, reference, options.pixelsPerDegree);
  result.relMse = relMse(test, reference);
  result.smape = smape(test, reference);
  result.bias = relativeBias(test, reference);
  result.psnr = psnr(testDisplay, referenceDisplay);
  result.ssim = ssim(testDisplay, referenceDisplay);
  return result;
}

// ---- Heat map
// ---------------------------------------------------------------------------------------------------------

glm::vec3 errorColorMap(float t) {
  // Display (sRGB-encoded) colours at t = 0, 1/8, ..., 1, read off matplotlib's "magma" (Smith and van der Walt),
  // the map the FLIP paper shows its errors in: perceptually ordered, and black where there is no error.
  static const glm::vec3 kPoints[] = {{0.001f, 0.000f, 0.014f}, {0.117f, 0.055f, 0.268f}, {0.311f, 0.080f, 0.470f},
                                      {0.510f, 0.146f, 0.505f}, {0.716f, 0.215f, 0.475f}, {0.894f, 0.326f, 0.397f},
                                      {0.981f, 0.532f, 0.394f}, {0.996f, 0.766f, 0.536f}, {0.987f, 0.991f, 0.750f}};
  constexpr int kSegments = 8;
  float x = std::clamp(sane(t), 0.0f, 1.0f) * kSegments;
  int i = std::min(static_cast<int>(x), kSegments - 1);
  float f = x - static_cast<float>(i);
  return kPoints[i] * (1.0f - f) + kPoints[i + 1] * f;
}

namespace {

// A 3x5 pixel font: each glyph is five rows of three columns, '#' lit.
const char* glyph(char c) {
  switch (c) {
    case '0':
      return "####.##.##.####";
    case '1':
      return ".#.##..#..#.###";
    case '2':
      return "###..#####..###";
    case '3':
      return "###..####..####";
    case '4':
      return "#.##.####..#..#";
    case '5':
      return "####..###..####";
    case '6':
      return "####..####.####";
    case '7':
      return "###..#..#..#..#";
    case '8':
      return "####.#####.####";
    case '9':
      return "####.####..####";
    case '.':
      return ".............#.";
    case '-':
      return "......###......";
    case 'M':
      return "#.########.##.#";
    case 'I':
      return "###.#..#..#.###";
    case 'N':
      return "##.#.##.##.##.#";
    case 'A':
      return ".#.#.#####.##.#";
    case 'X':
      return "#.##.#.#.#.##.#";
    case 'E':
      return "####..##.#..###";
    default:
      return "...............";
  }
}

struct Canvas {
  ImageRGBA8& image;
  void fill(int x0, int y0, int x1, int y1, glm::vec3 color) {  // [x0, x1) x [y0, y1), clipped
    x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        uint8_t* p = &image.pixels[(static_cast<size_t>(y) * image.width + x) * 4];
        for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255.0f));
        p[3] = 255;
      }
  }
  int textWidth(const std::string& text, int scale) const { return static_cast<int>(text.size()) * 4 * scale - scale; }
  void text(int x, int y, const std::string& s, int scale, glm::vec3 color) {
    for (char c : s) {
      const char* g = glyph(c);
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (g[row * 3 + col] == '#')
            fill(x + col * scale, y + row * scale, x + (col + 1) * scale, y + (row + 1) * scale, color);
      x += 4 * scale;
    }
  }
};

}  // namespace

ImageRGBA8 errorHeatmap(const ErrorMap& error) {
  int width = std::max(error.width, 160);
  int scale = width >= 640 ? 2 : 1;
  int legendHeight = 32 * scale;
  ImageRGBA8 image{width, error.height + legendHeight, {}};
  image.pixels.assign(static_cast<size_t>(image.width) * image.height * 4, 0);
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  Canvas canvas{image};
  for (int y = 0; y < error.height; ++y)
    for (int x = 0; x < error.width; ++x)
      canvas.fill(x, y, x + 1, y + 1, errorColorMap(error.values[static_cast<size_t>(y) * error.width + x]));

  const glm::vec3 white(0.9f), cyan(0.2f, 0.9f, 0.9f);
  int margin = 8 * scale, barTop = error.height + 3 * scale, barBottom = barTop + 10 * scale;
  int barWidth = width - 2 * margin;
  auto barX = [&](float t) {
    return margin + static_cast<int>(std::lround(std::clamp(sane(t), 0.0f, 1.0f) * static_cast<float>(barWidth - 1)));
  };
  for (int x = 0; x < barWidth; ++x)
    canvas.fill(margin + x, barTop, margin + x + 1, barBottom,
                errorColorMap(static_cast<float>(x) / static_cast<float>(barWidth - 1)));
  for (float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
    canvas.fill(barX(t), barBottom, barX(t) + scale, barBottom + 3 * scale, white);
  // Where the map's values lie: white at its min and max, cyan at its mean (2 pixels above and below the bar).
  for (float t : {error.min, error.max})
    canvas.fill(barX(t), barTop - 2 * scale, barX(t) + scale, barBottom + 2 * scale, white);
  canvas.fill(barX(error.mean), barTop - 2 * scale, barX(error.mean) + scale, barBottom + 2 * scale, cyan);
  int labelTop = barBottom + 4 * scale;
  canvas.text(barX(0.0f) - scale, labelTop, "0", scale, white);
  canvas.text(barX(0.5f) - canvas.textWidth(".5", scale) / 2, labelTop, ".5", scale, white);
  canvas.text(barX(1.0f) - canvas.textWidth("1", scale) + scale, labelTop, "1", scale, white);
  std::string summary = fmt::format("MIN {:.3f} MAX {:.3f} MEAN {:.3f}", error.min, error.max, error.mean);
  canvas.text(margin, labelTop + 7 * scale, summary, scale, white);
  return image;
}

}  // namespace lucent
