#include <stdio.h>
#include <pthread.h>
#include <time.h>
#include <math.h>
static double now(){struct timespec t;clock_gettime(CLOCK_MONOTONIC,&t);return t.tv_sec+t.tv_nsec*1e-9;}
void* work(void*a){ volatile float s=0; float x=1.0001f; for(long i=0;i<200000000;i++){ x = x*1.0000001f + 0.0000001f; } s=x; return 0;}
void* work2(void*a){ float acc=0; for(int i=1;i<20000000;i++){ acc += powf((float)i*1e-7f, 1.7f);} volatile float s=acc; return 0;}
int main(){ for(int k=0;k<2;k++){ void*(*f)(void*)= k?work2:work; double t=now(); f(0); double t1=now()-t;
 pthread_t a,b; t=now(); pthread_create(&a,0,f,0); pthread_create(&b,0,f,0); pthread_join(a,0); pthread_join(b,0); double t2=now()-t;
 printf("%s: 1 thread %.2fs, 2 threads %.2fs\n", k?"powf":"fma-chain", t1, t2);} }
