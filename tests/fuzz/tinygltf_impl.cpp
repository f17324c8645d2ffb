// tinygltf_impl.cpp: tinygltf's implementation, compiled into the fuzz build with coverage
// instrumentation (Debian ships it only as an uninstrumented libtinygltf.so). Images are never
// decoded by gmlrun (mesh_io installs its own image loader), so stb is left out; the two default
// image callbacks the header's TinyGLTF class points at are defined here as refusals.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

namespace tinygltf {

bool LoadImageData(Image*, const int, std::string* err, std::string*, int, int, const unsigned char*, int, void*) {
  if (err) *err += "image decoding is not built into the fuzz build\n";
  return false;
}

bool WriteImageData(const std::string*, const std::string*, const Image*, bool, std::string*, void*) { return false; }

}  // namespace tinygltf
