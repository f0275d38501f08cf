// tinygltf's implementation, compiled once here (Debian ships the header; its shared library would bring its own
// stb_image decoding, which we do not want). Image decoding and file-system image loading are off: the loader hands
// encoded bytes to our image_io (gltf_loader.cpp), so every image follows one warning/placeholder path.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
