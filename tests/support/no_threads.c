/* Preloaded into the test binaries that are not marked THREADS (tests/CMakeLists.txt), in place
 * of pthread_create: such a binary is left out of the ThreadSanitizer build, so a thread it
 * started would go unchecked. Starting one fails the test run with this message instead. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

int pthread_create(pthread_t* thread, const pthread_attr_t* attr, void* (*start)(void*),
                   void* arg) {
  (void)thread;
  (void)attr;
  (void)start;
  (void)arg;
  fputs(
      "facet tests: this binary started a thread; mark it THREADS in tests/CMakeLists.txt so "
      "that ThreadSanitizer runs it\n",
      stderr);
  abort();
}
