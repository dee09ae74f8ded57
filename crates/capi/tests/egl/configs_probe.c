/* Probe (run by hand, docs/mesa-findings.md "EGL configs"): lists the surfaceless platform's
 * configs and what eglChooseConfig returns. cc configs_probe.c -lEGL && ./a.out */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
int main(){
  PFNEGLGETPLATFORMDISPLAYEXTPROC gpd=(void*)eglGetProcAddress("eglGetPlatformDisplayEXT");
  EGLDisplay d = gpd(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  EGLint ma,mi; printf("init %d\n", eglInitialize(d,&ma,&mi)); printf("ver %d.%d\n",ma,mi);
  printf("vendor %s\nversion %s\napis %s\next %s\n", eglQueryString(d,EGL_VENDOR),eglQueryString(d,EGL_VERSION),eglQueryString(d,EGL_CLIENT_APIS),eglQueryString(d,EGL_EXTENSIONS));
  printf("client ext %s\n", eglQueryString(EGL_NO_DISPLAY,EGL_EXTENSIONS));
  EGLConfig c[200]; EGLint n; eglGetConfigs(d,c,200,&n); printf("%d configs\n",n);
  for(int i=0;i<n;i++){ EGLint v[20]; int a[]={EGL_CONFIG_ID,EGL_RED_SIZE,EGL_GREEN_SIZE,EGL_BLUE_SIZE,EGL_ALPHA_SIZE,EGL_BUFFER_SIZE,EGL_DEPTH_SIZE,EGL_STENCIL_SIZE,EGL_SAMPLES,EGL_SURFACE_TYPE,EGL_RENDERABLE_TYPE,EGL_CONFORMANT,EGL_CONFIG_CAVEAT,EGL_NATIVE_VISUAL_ID,EGL_MAX_PBUFFER_WIDTH,EGL_COLOR_BUFFER_TYPE,EGL_SAMPLE_BUFFERS,EGL_BIND_TO_TEXTURE_RGBA, EGL_LEVEL, EGL_TRANSPARENT_TYPE};
    for(int k=0;k<20;k++) eglGetConfigAttrib(d,c[i],a[k],&v[k]);
    printf("id=%d rgba=%d%d%d%d buf=%d d=%d s=%d samples=%d st=0x%x rt=0x%x conf=0x%x cav=0x%x vis=%d maxw=%d cbt=0x%x sb=%d btt=%d lvl=%d tt=0x%x\n",v[0],v[1],v[2],v[3],v[4],v[5],v[6],v[7],v[8],v[9],v[10],v[11],v[12],v[13],v[14],v[15],v[16],v[17],v[18],v[19]);}
  EGLint at[]={EGL_RED_SIZE,1,EGL_GREEN_SIZE,1,EGL_BLUE_SIZE,1,EGL_ALPHA_SIZE,1,EGL_DEPTH_SIZE,1,EGL_STENCIL_SIZE,1,EGL_RENDERABLE_TYPE,EGL_OPENGL_BIT,EGL_NONE};
  eglChooseConfig(d,at,c,200,&n); printf("choose rgba d s -> %d:", n); for(int i=0;i<n;i++){EGLint id; eglGetConfigAttrib(d,c[i],EGL_CONFIG_ID,&id); printf(" %d",id);} printf("\n");
  return 0;}
