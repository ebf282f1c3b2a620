#pragma once
// What the kernel says about this process (Linux /proc/self), for the scripted benchmark and soak.
#include <string>

namespace momask::studio {

// A /proc/self/status field in kB ("VmRSS", "VmHWM") as MB; "Threads" as a count. 0 when absent.
double procStatusMb(const std::string& field);
long procStatusCount(const std::string& field);
// Entries of /proc/self/fd: the open file descriptors (-1 when it cannot be read).
int openFileDescriptors();
// Bytes the program holds from malloc (glibc's mallinfo2 over all arenas, mmapped blocks included)
// in MB: what a leak grows, unlike the RSS, which also counts freed memory the allocator keeps.
double heapInUseMb();
// Hands the allocator's free memory back to the kernel (malloc_trim) and then reads VmRSS in MB.
double rssAfterTrimMb();

}  // namespace momask::studio
