// The reference for the wasm LBS kernel (skinning.kernel.wasm-vs-c.*): the same algorithm as
// lbsKernel.wat in C with 128-bit SSE and FMA intrinsics (gcc -O3 -march=native), so the row shows how
// close the wasm kernel comes to what this CPU does at the same vector width.
// Usage: lbs128 DIR INFLUENCES MS. DIR holds matrices.bin (16 f32 per joint, column-major), joints.bin
// (u16 per influence), weights.bin (f32 per influence) and positions.bin (3 f32 per vertex). Skins
// repeatedly for at least MS ms of wall time, prints vertices per CPU second, writes DIR/out.bin.
#include <immintrin.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static void *readAll(const char *dir, const char *name, long *bytes) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "rb");
  if (!f) { perror(path); exit(2); }
  fseek(f, 0, SEEK_END);
  *bytes = ftell(f);
  fseek(f, 0, SEEK_SET);
  void *data = aligned_alloc(64, (*bytes + 16 + 63) & ~63L);
  if (fread(data, 1, *bytes, f) != (size_t)*bytes) { perror(path); exit(2); }
  fclose(f);
  return data;
}

static double now(clockid_t clock) {
  struct timespec t;
  clock_gettime(clock, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

#ifdef __FMA__
#define MADD(a, b, c) _mm_fmadd_ps(a, b, c)
#else
#define MADD(a, b, c) _mm_add_ps(_mm_mul_ps(a, b), c)
#endif

// Per call, as the wasm kernel: the column-major matrices are transposed to rows, then per vertex
// R = Σ w·rows(T_j) and p' = R·(x, y, z, 1).
static void skin(int count, int influences, int jointCount, const float *matrices, float *rows,
                 const uint16_t *joints, const float *weights, const float *pos, float *out) {
  for (int j = 0; j < jointCount; j++) {
    __m128 a = _mm_load_ps(matrices + 16 * j), b = _mm_load_ps(matrices + 16 * j + 4);
    __m128 c = _mm_load_ps(matrices + 16 * j + 8), d = _mm_load_ps(matrices + 16 * j + 12);
    _MM_TRANSPOSE4_PS(a, b, c, d);
    _mm_store_ps(rows + 12 * j, a);
    _mm_store_ps(rows + 12 * j + 4, b);
    _mm_store_ps(rows + 12 * j + 8, c);
  }
  for (int v = 0; v < count; v++) {
    __m128 r0 = _mm_setzero_ps(), r1 = _mm_setzero_ps(), r2 = _mm_setzero_ps();
    // Groups of 4 influences; a group whose weights are all zero is skipped (as in the wasm kernel).
    for (int g = 0; g < influences; g += 4) {
      const float *w = weights + v * influences + g;
      if (_mm_movemask_ps(_mm_cmpneq_ps(_mm_loadu_ps(w), _mm_setzero_ps())) == 0) continue;
      for (int k = 0; k < 4; k++) {
        const float *m = rows + 12 * joints[v * influences + g + k];
        __m128 s = _mm_set1_ps(w[k]);
        r0 = MADD(s, _mm_load_ps(m), r0);
        r1 = MADD(s, _mm_load_ps(m + 4), r1);
        r2 = MADD(s, _mm_load_ps(m + 8), r2);
      }
    }
    __m128 p = _mm_setr_ps(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0f);
    __m128 d0 = _mm_mul_ps(r0, p), d1 = _mm_mul_ps(r1, p), d2 = _mm_mul_ps(r2, p);
    __m128 sum = _mm_hadd_ps(_mm_hadd_ps(d0, d1), _mm_hadd_ps(d2, d2));
    _mm_storeu_ps(out + 3 * v, sum);  // the 4th lane lands on the next x, overwritten next
  }
}

int main(int argc, char **argv) {
  if (argc != 4) { fprintf(stderr, "usage: lbs128 DIR INFLUENCES MS\n"); return 2; }
  const char *dir = argv[1];
  int influences = atoi(argv[2]);
  double ms = atof(argv[3]);
  long mb, jb, wb, pb;
  float *matrices = readAll(dir, "matrices.bin", &mb);
  uint16_t *joints = readAll(dir, "joints.bin", &jb);
  float *weights = readAll(dir, "weights.bin", &wb);
  float *pos = readAll(dir, "positions.bin", &pb);
  int jointCount = mb / 64, count = pb / 12;
  if (wb != 4L * influences * count || jb != 2L * influences * count) { fprintf(stderr, "sizes disagree\n"); return 2; }
  float *rows = aligned_alloc(64, 48L * jointCount + 64);
  float *out = aligned_alloc(64, (12L * count + 16 + 63) & ~63L);
  for (int i = 0; i < 20; i++) skin(count, influences, jointCount, matrices, rows, joints, weights, pos, out);
  double wall = now(CLOCK_MONOTONIC), cpu = now(CLOCK_PROCESS_CPUTIME_ID);
  long calls = 0;
  do {
    skin(count, influences, jointCount, matrices, rows, joints, weights, pos, out);
    calls++;
  } while ((now(CLOCK_MONOTONIC) - wall) * 1000 < ms);
  cpu = now(CLOCK_PROCESS_CPUTIME_ID) - cpu;
  printf("%.6e\n", (double)calls * count / cpu);
  char path[4096];
  snprintf(path, sizeof path, "%s/out.bin", dir);
  FILE *f = fopen(path, "wb");
  fwrite(out, 4, 3L * count, f);
  fclose(f);
  return 0;
}
