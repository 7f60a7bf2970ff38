/* fuzz_scenario: the scenario loader on arbitrary bytes. It must return 0
 * or -1 with a message "file:line: ..." and never crash, hang or leak. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scenario.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static scenario_t s;
    static char path[64];
    char err[512] = "";
    if (!path[0])
        snprintf(path, sizeof path, "/tmp/fuzz_scenario_%d.yaml", (int)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        abort();
    fwrite(data, 1, size, f);
    fclose(f);
    int rc = scenario_load(&s, path, err, sizeof err);
    if (rc != 0 && (rc != -1 || strncmp(err, path, strlen(path)) != 0))
        abort();   /* a failure must name the file */
    return 0;
}
