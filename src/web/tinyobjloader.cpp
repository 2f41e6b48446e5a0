// tinyobjloader's implementation for the browser build (the desktop links Debian's library).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
