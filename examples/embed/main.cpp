// Loads a glTF scene, renders it headless with global illumination, and writes the image: Lucent as a library.
//   lucent_embed SCENE.gltf OUT.png [WIDTH HEIGHT [KEY=VALUE ...]]   (settings as `lucent render --set` takes them)
#include <lucent/lucent.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc < 3 || argc == 4) {
    std::fprintf(stderr, "usage: %s SCENE.gltf OUT.png [WIDTH HEIGHT [KEY=VALUE ...]]\n", argv[0]);
    return 2;
  }
  try {
    int width = argc >= 5 ? std::stoi(argv[3]) : 320, height = argc >= 5 ? std::stoi(argv[4]) : 180;
    lucent::HeadlessContext context;  // EGL: the GPU's device platform, else Mesa's llvmpipe
    lucent::Scene scene = lucent::loadGltf(argv[1]);
    lucent::Settings settings;
    lucent::applyPreset(settings, "balanced");
    for (int i = 5; i < argc; ++i) lucent::applySetting(settings, argv[i]);  // refused past the table's bounds
    lucent::Engine engine(scene, settings);
    float aspect = static_cast<float>(width) / static_cast<float>(height);
    // The file's first camera, else one that frames the scene from a three-quarter view above.
    lucent::CameraView camera =
        scene.cameraNodes.empty() ? lucent::framingCamera(scene, aspect) : lucent::sceneCamera(scene, 0, aspect);
    int frames = engine.settle(camera, width, height);  // the bounce light converges over frames
    lucent::ImageRGBA32F hdr = engine.readHdr();
    double sum = 0.0;
    for (size_t i = 0; i < hdr.pixels.size(); i += 4)
      sum += 0.2126 * hdr.pixels[i] + 0.7152 * hdr.pixels[i + 1] + 0.0722 * hdr.pixels[i + 2];
    lucent::writePng(argv[2], engine.readLdr());
    std::printf("%s: %dx%d, settled after %d frames, mean luminance %.4f\n", argv[2], width, height, frames,
                sum / static_cast<double>(width * height));
    for (const lucent::PassTime& t : engine.passTimes())
      std::printf("  %-20s %8.3f ms (median of %zu)\n", t.pass.c_str(), t.medianMs, t.frames);
    return 0;
  } catch (const lucent::Error& error) {
    std::fprintf(stderr, "lucent_embed: %s\n", error.what());
    return 1;
  }
}
