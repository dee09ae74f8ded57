/* clause: GL 1.5 §3.6.4 tables 3.5-3.8 and §3.8.1 glTexImage2D unpacks format GL_BGRA type GL_UNSIGNED_SHORT_1_5_5_5_REV (alignment 4, 5×4) into GL_RGBA8 exactly as Mesa converts it; /work/probes/texture-sampling/FINDINGS.md §5 */
#define TX_FMT GL_BGRA
#define TX_TYPE GL_UNSIGNED_SHORT_1_5_5_5_REV

#include "tex_unpack.h"
