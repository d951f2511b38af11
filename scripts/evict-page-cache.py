#!/usr/bin/env python3
"""Evicts files from the kernel's page cache, for cold-load measurements (docs/PERF.md, "Scene load").

    scripts/evict-page-cache.py PATH...

Every regular file under each PATH (a file or a folder, recursively) is flushed to disk (fsync: dirty pages,
e.g. a texture cache just written, cannot be dropped) and then dropped from the page cache with
posix_fadvise(POSIX_FADV_DONTNEED). No root needed, unlike /proc/sys/vm/drop_caches, and nothing else on the
machine loses its cache. Prints how many files and bytes were evicted. Missing paths are reported and skipped.
"""
import os
import sys


def evict(path):
    descriptor = os.open(path, os.O_RDONLY)
    try:
        os.fsync(descriptor)
        os.posix_fadvise(descriptor, 0, 0, os.POSIX_FADV_DONTNEED)
        return os.fstat(descriptor).st_size
    finally:
        os.close(descriptor)


def files_under(path):
    if os.path.isfile(path):
        yield path
        return
    for folder, _, names in os.walk(path):
        for name in names:
            candidate = os.path.join(folder, name)
            if os.path.isfile(candidate) and not os.path.islink(candidate):
                yield candidate


def main(paths):
    if not paths:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    files = 0
    total = 0
    for path in paths:
        if not os.path.exists(path):
            print(f"evict-page-cache: {path}: not found, skipped", file=sys.stderr)
            continue
        for name in files_under(path):
            total += evict(name)
            files += 1
    print(f"evicted {files} files, {total / (1 << 20):.1f} MiB")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
