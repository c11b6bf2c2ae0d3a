// The fragment stages compiled for the scalar build (see fragment/routine.h;
// the compile flags are set in libgl_shim/CMakeLists.txt).
#define GLSHIM_ISA_NS isa_scalar
#define GLSHIM_ISA_SCALAR 1
#include "fragment/stages_impl.h"
