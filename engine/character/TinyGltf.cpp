// The one translation unit with tinygltf's implementation (Debian's libtinygltf-dev header).
// Images are never decoded: no stb_image, no external image files; readers install an image
// callback that skips them, so a .glb with embedded textures still loads.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
