/* nutate — fuzz harness helper: the readers under test take a path, so each input is written
 * to one file of this process's own under /tmp (rewritten in place for every input). */
#ifndef NT_FUZZ_INPUT_FILE_H
#define NT_FUZZ_INPUT_FILE_H

#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* Writes data to /tmp/nutate-fuzz-TAG-PID.EXT and returns that path (static storage), or NULL. */
static const char *nt_fuzz_input_file(const char *tag, const char *ext, const uint8_t *data, size_t size)
{
    static char path[256];
    static int fd = -1;
    if (fd < 0) {
        snprintf(path, sizeof path, "/tmp/nutate-fuzz-%s-%ld.%s", tag, (long)getpid(), ext);
        fd = open(path, O_RDWR | O_CREAT | O_TRUNC, 0600);
        if (fd < 0)
            return NULL;
    }
    if (ftruncate(fd, 0) != 0)
        return NULL;
    size_t done = 0;
    while (done < size) {
        ssize_t n = pwrite(fd, data + done, size - done, (off_t)done);
        if (n <= 0)
            return NULL;
        done += (size_t)n;
    }
    return path;
}

#endif
