/* clause: GL 1.5 §3.8.1 table 3.16 legacy internal format 4 (components): the precision Mesa stores it with, GL_TEXTURE_*_SIZE, REPLACE and MODULATE by its base format (§3.8.13); /work/probes/texture-sampling/FINDINGS.md §5, probe_formats.out */
#define TX_IFMT 4
#include "tex_format.h"
