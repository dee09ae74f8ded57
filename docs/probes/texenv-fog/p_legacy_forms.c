/* run: gcc -O1 -ffp-contract=off -o p_legacy_forms p_legacy_forms.c -lm && ./p_legacy_forms > p_legacy_forms.out
 * Prints the optimised per-channel expressions ref_texenv.c derives for one legacy-mode unit (no GL needed). */
#include <stdio.h>
#include "ref_texenv.c"
int main(void) {
    const unsigned fm[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
    const char *fn[6] = {"ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA"};
    const unsigned md[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    const char *mn[5] = {"REPLACE", "MODULATE", "DECAL", "BLEND", "ADD"};
    printf("tex0.c = texel component c (after base-format expansion), prim0 = primary colour, env0 = GL_TEXTURE_ENV_COLOR,\n"
           "sec = secondary colour; (a + b) etc. are f32 operations in exactly this order; min(max(x,0),1) = clamp.\n");
    for (int cs = 0; cs < 2; cs++)
        for (int m = 0; m < 5; m++)
            for (int f = 0; f < 6; f++) {
                te_state s; memset(&s, 0, sizeof s);
                s.nunits = 1; s.unit[0].enabled = 1; s.unit[0].base_format = fm[f]; s.unit[0].env_mode = md[m];
                s.color_sum = cs;
                static te_prog p; te_build(&p, &s);
                printf("%s %s%s:\n", mn[m], fn[f], cs ? " + colour sum" : "");
                te_print(&p);
            }
    return 0;
}
