/* clause: GL 1.5 §3.6.4 tables 3.5-3.8 and §3.8.1 glTexImage2D unpacks format GL_RGBA type GL_UNSIGNED_SHORT (alignment 4, 5×4) into GL_RGBA8 exactly as Mesa converts it; /work/probes/texture-sampling/FINDINGS.md §5 */
#define TX_FMT GL_RGBA
#define TX_TYPE GL_UNSIGNED_SHORT

#include "tex_unpack.h"
