/* clause: GL 1.5 §3.8.1 table 3.16 internal format GL_ALPHA12: the precision Mesa stores it with, GL_TEXTURE_*_SIZE, REPLACE and MODULATE by its base format (§3.8.13); /work/probes/texture-sampling/FINDINGS.md §5, probe_formats.out */
#define TX_IFMT GL_ALPHA12
#include "tex_format.h"
