// The specialised fragment paths. A kernel receives an 8x8 block of covered
// pixels (bit 8*r + k of mask = pixel (bx + k, by + r)) of one primitive and
// runs the fragment operations of GL 1.5 chapter 4.1 on them in order:
// (pixel ownership and scissor are already folded into the coverage) depth
// buffer test (4.1.6), depth write, colour computation, colour mask (4.2.2)
// and write. One kernel is instantiated per small state key (KernelKey) and
// chosen once per DrawState; "Generic" and "Partial" are the fallbacks.
#pragma once
#include <cstdint>
#include <string>

#include "fragment/block.h"
#include "raster/prim.h"

namespace glshim::fragment {

enum class DepthPath : uint8_t { Off, Less, Lequal, Always, Generic };
enum class ColorPath : uint8_t { All, Partial, None };
enum class ShadePath : uint8_t { Flat, Smooth, Shader };

struct KernelKey {
    DepthPath depth = DepthPath::Off;
    bool depth_write = false;
    ColorPath color = ColorPath::All;
    ShadePath shade = ShadePath::Smooth;
};

constexpr int kNumDepthPaths = 5, kNumColorPaths = 3, kNumShadePaths = 3;
constexpr int kNumKernels = kNumDepthPaths * 2 * kNumColorPaths * kNumShadePaths;


// The key a draw state calls for, in canonical form (features that cannot
// matter are switched off: no depth write without depth test, no shading
// without colour writes, ...).
KernelKey kernel_key(const raster::DrawState& s);
int kernel_index(const KernelKey& k);
BlockFn kernel_function(int index);
// e.g. "depth=less+write color=all smooth"
std::string kernel_name(int index);

}  // namespace glshim::fragment
