#include "engine/data/DatasetScan.h"

#include <algorithm>
#include <map>
#include <set>

#include "engine/data/FilesUnder.h"
#include "engine/util/Error.h"

namespace momask::data {

namespace fs = std::filesystem;

namespace {

bool isBandaiDataFolder(const fs::path& folder) {
    const fs::path cfg = folder.parent_path() / "cfg";
    return folder.filename() == "data" && fs::is_regular_file(cfg / "content_label.txt") &&
           fs::is_regular_file(cfg / "style_label.txt");
}

}  // namespace

DatasetScan scanDataset(const fs::path& rootIn) {
    std::error_code error;
    const fs::path root = fs::weakly_canonical(rootIn, error);
    if (error || !fs::is_directory(root)) throw errorAt(rootIn.string(), 0, "dataset root is not a folder");

    std::map<fs::path, std::vector<fs::path>> filesByFolder;
    for (const fs::path& file : filesUnder(root)) filesByFolder[file.parent_path()].push_back(file);

    DatasetScan scan;
    const auto relative = [&](const fs::path& p) { return p.lexically_relative(root).generic_string(); };
    const auto addInput = [&](const fs::path& p) {
        scan.inputs.push_back({relative(p), fs::file_size(p), fs::last_write_time(p).time_since_epoch().count()});
    };
    for (const auto& [folder, files] : filesByFolder) {
        const bool bandai = isBandaiDataFolder(folder);
        std::set<fs::path> present(files.begin(), files.end());
        const auto beside = [&](const fs::path& file, const char* extension) {
            fs::path side = file;
            side.replace_extension(extension);
            return present.count(side) ? side : fs::path();
        };
        if (bandai) {
            addInput(folder.parent_path() / "cfg" / "content_label.txt");
            addInput(folder.parent_path() / "cfg" / "style_label.txt");
        }
        for (const fs::path& file : files) {
            if (isBvhFile(file)) {
                addInput(file);
                TakeSource take;
                take.bvh = file;
                take.relative = relative(file);
                take.labelFile = beside(file, ".json");
                if (bandai) {
                    take.layout = Layout::BandaiNamco;
                    take.dataset = folder.parent_path().filename().string();
                    take.bandaiCfg = folder.parent_path() / "cfg";
                    if (take.labelFile.empty()) {
                        scan.skipped.push_back({take.relative, "no label file " + file.stem().string() +
                                                                   ".json beside it (Bandai Namco layout)"});
                        continue;
                    }
                } else {
                    if (const fs::path flag = beside(file, ".flagged"); !flag.empty()) {
                        addInput(flag);
                        scan.skipped.push_back({take.relative, "flagged as bad (" + flag.filename().string() + " beside it)"});
                        continue;
                    }
                    take.dataset = folder.filename().string();
                    take.captionFile = beside(file, ".txt");
                    if (!take.captionFile.empty()) addInput(take.captionFile);
                }
                if (!take.labelFile.empty()) addInput(take.labelFile);
                scan.takes.push_back(std::move(take));
            } else if (bandai && hasExtension(file, ".json")) {
                fs::path bvh = file;
                if (!present.count(bvh.replace_extension(".bvh"))) {
                    addInput(file);
                    scan.skipped.push_back({relative(file), "label file without motion: " + bvh.filename().string() +
                                                                " is missing"});
                }
            }
        }
    }
    const auto byRelative = [](const auto& a, const auto& b) { return a.relative < b.relative; };
    std::sort(scan.takes.begin(), scan.takes.end(), byRelative);
    std::sort(scan.inputs.begin(), scan.inputs.end(), byRelative);
    std::sort(scan.skipped.begin(), scan.skipped.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
    return scan;
}

}  // namespace momask::data
