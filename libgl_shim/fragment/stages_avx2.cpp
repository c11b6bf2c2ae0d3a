// The fragment stages compiled for the avx2 build (see fragment/routine.h;
// the compile flags are set in libgl_shim/CMakeLists.txt).
#define GLSHIM_ISA_NS isa_avx2
#include "fragment/stages_impl.h"
