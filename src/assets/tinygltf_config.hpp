#pragma once
// The one way our code includes tinygltf: its class layout and inline constructor depend on these macros, so every
// translation unit must see the same ones. Image decoding and file-system image loading are off: the loader hands
// encoded bytes to our image_io (gltf_loader.cpp), so every image follows one warning/placeholder path.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
