// The fragment stages compiled for the sse2 build (see fragment/routine.h;
// the compile flags are set in libgl_shim/CMakeLists.txt).
#define GLSHIM_ISA_NS isa_sse2
#include "fragment/stages_impl.h"
