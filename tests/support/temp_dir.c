/* A fresh folder per test program (see temp_dir.h). */
#define _GNU_SOURCE /* mkdtemp */
#include "temp_dir.h"

#include "check.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int temp_dir_make(char *dir, size_t size, const char *binary_dir, const char *name)
{
    char parent[400];
    snprintf(parent, sizeof parent, "%s/tests", binary_dir);
    test_make_dir(parent);
    snprintf(dir, size, "%s/%s-XXXXXX", parent, name);
    return mkdtemp(dir) == NULL ? -1 : 0;
}

int temp_dir_remove(const char *dir, int *temps)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        return -1;
    }
    int dots = 0;
    struct dirent *e;
    char path[1100];
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
            dots += (e->d_name[0] == '.');
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
    }
    closedir(d);
    if (temps != NULL) {
        *temps = dots;
    }
    return rmdir(dir) != 0 ? -1 : 0;
}
