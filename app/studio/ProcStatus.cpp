#include "app/studio/ProcStatus.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <malloc.h>

namespace momask::studio {
namespace {

// The first number after "FIELD:" in /proc/self/status; 0 when the field is absent.
double statusNumber(const std::string& field) {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind(field + ":", 0) == 0) {
            std::istringstream in(line.substr(field.size() + 1));
            double value = 0.0;
            in >> value;
            return value;
        }
    return 0.0;
}

}  // namespace

double procStatusMb(const std::string& field) { return statusNumber(field) / 1024.0; }

long procStatusCount(const std::string& field) { return static_cast<long>(statusNumber(field)); }

int openFileDescriptors() {
    std::error_code error;
    int n = 0;
    for (std::filesystem::directory_iterator it("/proc/self/fd", error), end; !error && it != end; it.increment(error)) ++n;
    return error ? -1 : n - 1;   // less the descriptor of the listing itself
}

double heapInUseMb() {
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
}

double rssAfterTrimMb() {
    malloc_trim(0);
    return procStatusMb("VmRSS");
}

}  // namespace momask::studio
