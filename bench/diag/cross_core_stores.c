/* cross_core_stores.c — what a scene's record stores cost when another core read the lines last.
 *
 * A writer thread fills 256 KB buffers with 128-byte records (as the application thread stores
 * set-up triangles), a reader thread reads each buffer after it (as the raster thread draws
 * them), with at most 3 buffers written ahead of the reader; buffers are reused round robin.
 * Prints the writer's and the reader's time per record.
 *
 * Build: gcc -O2 -mclflushopt -mprfchw -o cross_core_stores cross_core_stores.c -lpthread
 * Usage: ./cross_core_stores BUFFERS PREFETCH FLUSH [noread]
 *   BUFFERS   buffers in the ring (4: a buffer is rewritten soon after the reader read it)
 *   PREFETCH  prefetchw this many records ahead of the writer (0: none)
 *   FLUSH     0: none; 1: the reader flushes (clflushopt) each buffer after reading it;
 *             2: the writer flushes the next buffer (already read) before writing a buffer
 *   noread    the reader does not read the buffers (the writer's cost with no other reader)
 * Session 12 (BENCHMARKS.md, history 19): writer 13-17 ns a record in fast spells of the machine,
 * 58-78 ns in slow ones, 8-15 ns with no reader; with the reader flushing, 14-17 ns in both. */
#define _GNU_SOURCE
#include <immintrin.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define RECORD 128
#define RECORDS 2048
#define BUFFER (RECORD * RECORDS)
#define ROUNDS 4000
#define MAX_BUFFERS 64

static int buffers, prefetch, flush, no_read;
static char *buffer[MAX_BUFFERS];
static atomic_long written, read_done;
static double reader_seconds;
static volatile long sink;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static void flush_buffer(char *b)
{
    for (int o = 0; o < BUFFER; o += 64)
        _mm_clflushopt(b + o);
}

static void *reader(void *arg)
{
    (void)arg;
    for (long i = 0; i < ROUNDS; i++) {
        while (atomic_load_explicit(&written, memory_order_acquire) <= i)
            _mm_pause();
        char *b = buffer[i % buffers];
        double t0 = now();
        long sum = 0;
        for (int r = 0; r < RECORDS && !no_read; r++) {
            sum += *(long *)(b + r * RECORD) + *(long *)(b + r * RECORD + 64);
            for (volatile int w = 0; w < 20; w++) /* some work per record */
                ;
        }
        if (flush == 1)
            flush_buffer(b);
        reader_seconds += now() - t0;
        sink = sum;
        atomic_store_explicit(&read_done, i + 1, memory_order_release);
    }
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s BUFFERS PREFETCH FLUSH [noread]\n", argv[0]);
        return 2;
    }
    buffers = atoi(argv[1]);
    prefetch = atoi(argv[2]);
    flush = atoi(argv[3]);
    no_read = argc > 4;
    if (buffers < 4 || buffers > MAX_BUFFERS || prefetch < 0 || flush < 0 || flush > 2) {
        fprintf(stderr, "BUFFERS 4..%d, PREFETCH >= 0, FLUSH 0..2\n", MAX_BUFFERS);
        return 2;
    }
    for (int i = 0; i < buffers; i++) {
        buffer[i] = aligned_alloc(64, BUFFER);
        if (!buffer[i])
            return 1;
        memset(buffer[i], 1, BUFFER);
    }
    pthread_t t;
    if (pthread_create(&t, NULL, reader, NULL) != 0)
        return 1;
    double writer_seconds = 0;
    __m128 v = _mm_set1_ps(1.0f);
    for (long i = 0; i < ROUNDS; i++) {
        while (i - atomic_load_explicit(&read_done, memory_order_acquire) >= 3)
            _mm_pause();
        char *b = buffer[i % buffers];
        double t0 = now();
        if (flush == 2)
            flush_buffer(buffer[(i + 1) % buffers]);
        for (int r = 0; r < RECORDS; r++) {
            if (prefetch && r + prefetch < RECORDS) {
                _m_prefetchw(b + (r + prefetch) * RECORD);
                _m_prefetchw(b + (r + prefetch) * RECORD + 64);
            }
            for (int k = 0; k < RECORD / 16; k++)
                _mm_store_ps((float *)(b + r * RECORD + 16 * k), v);
            v = _mm_add_ps(v, v);
            for (volatile int w = 0; w < 10; w++) /* setup's work per record */
                ;
        }
        writer_seconds += now() - t0;
        atomic_store_explicit(&written, i + 1, memory_order_release);
    }
    pthread_join(t, NULL);
    printf("buffers %d, prefetch %d, flush %d%s: writer %.1f ns a record, reader %.1f\n", buffers, prefetch, flush,
           no_read ? ", no reads" : "", writer_seconds / ROUNDS / RECORDS * 1e9, reader_seconds / ROUNDS / RECORDS * 1e9);
    return 0;
}
