/* clause: GL 1.5 §3.6.4 tables 3.5-3.8 and §3.8.1 glTexImage2D unpacks format GL_LUMINANCE_ALPHA type GL_UNSIGNED_BYTE (alignment 4, 5×4) into GL_LUMINANCE_ALPHA exactly as Mesa converts it; /work/probes/texture-sampling/FINDINGS.md §5 */
#define TX_FMT GL_LUMINANCE_ALPHA
#define TX_TYPE GL_UNSIGNED_BYTE
#define TX_IFMT GL_LUMINANCE_ALPHA
#include "tex_unpack.h"
