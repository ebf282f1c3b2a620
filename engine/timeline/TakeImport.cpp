#include "engine/timeline/TakeImport.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "engine/data/FilesUnder.h"
#include "engine/data/PlainLayout.h"
#include "engine/data/TextLines.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/Resample.h"
#include "engine/timeline/Retarget.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"
#include "engine/util/StagedFolder.h"

namespace momask::timeline {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> columns(const std::string& line) {
    std::vector<std::string> out;
    for (size_t start = 0;;) {
        const size_t tab = line.find('\t', start);
        out.push_back(data::trim(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start)));
        if (tab == std::string::npos) return out;
        start = tab + 1;
    }
}

// clip stem -> description, from a tab-separated file with "clip" and "description" columns.
std::map<std::string, std::string> readDescriptions(const fs::path& file) {
    std::map<std::string, std::string> out;
    if (file.empty()) return out;
    const std::vector<std::string> lines = data::splitLines(readFileBytes(file));
    const std::vector<std::string> header = lines.empty() ? std::vector<std::string>{} : columns(lines.front());
    const auto clip = std::find(header.begin(), header.end(), "clip"), text = std::find(header.begin(), header.end(), "description");
    if (clip == header.end() || text == header.end())
        throw Error(file.string() + ":1: the header must name the tab-separated columns 'clip' and 'description'");
    const size_t c = clip - header.begin(), t = text - header.begin();
    for (size_t i = 1; i < lines.size(); ++i) {
        const std::vector<std::string> row = columns(lines[i]);
        if (row.size() == 1 && row[0].empty()) continue;
        if (row.size() <= std::max(c, t) || row[c].empty() || row[t].empty())
            throw Error(file.string() + ":" + std::to_string(i + 1) + ": expected a clip name and a description");
        out[row[c]] = row[t];
    }
    return out;
}

bool onOurSkeleton(const motion::Skeleton& s, const character::SkinnedMesh& ours) {
    if (s.jointCount() != static_cast<int>(ours.jointNames.size())) return false;
    for (int j = 0; j < s.jointCount(); ++j)
        if (s.joint(j).name != ours.jointNames[j] || s.parent(j) != ours.jointParents[j]) return false;
    return true;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

}  // namespace

TakeImportReport importTakes(const TakeImportOptions& options, const character::SkinnedMesh& ourCharacter) {
    if (!fs::is_directory(options.source)) throw Error(options.source.string() + ": not a folder of BVH takes");
    const std::map<std::string, std::string> descriptions = readDescriptions(options.descriptions);
    const std::vector<fs::path> takes = data::bvhTakesUnder(options.source);
    StagedFolder staged(options.out, "choose a new --out folder (or delete this one to import again)");
    TakeImportReport report;
    for (const fs::path& relative : takes) {
        const fs::path in = options.source / relative, out = staged.path() / relative;
        try {
            const motion::Motion take = motion::readBvh(in);
            ImportedTake imported;
            imported.path = relative.generic_string();
            imported.retargeted = !onOurSkeleton(take.skeleton(), ourCharacter);
            const motion::Motion ours = imported.retargeted ? retargetToOurSkeleton(take, ourCharacter, options.fps)
                                        : std::abs(take.fps() - options.fps) < 1e-3f ? take
                                                                                     : motion::resample(take, options.fps);
            imported.frames = ours.frameCount();

            std::vector<std::string> captions;
            const fs::path captionFile = fs::path(in).replace_extension(".txt"), labelFile = fs::path(in).replace_extension(".json");
            if (fs::exists(captionFile)) {
                captions = data::readCaptionFile(captionFile);
            } else if (const auto found = descriptions.find(relative.stem().string()); found != descriptions.end()) {
                captions = {found->second};
            }
            fs::create_directories(out.parent_path());
            motion::writeBvh(ours, out);
            imported.captions = static_cast<int>(captions.size());
            if (!captions.empty()) writeFileAtomically(fs::path(out).replace_extension(".txt"), joinLines(captions));
            if (fs::exists(labelFile)) {
                data::readPlainLabels(labelFile);   // checked before it is copied
                writeFileAtomically(fs::path(out).replace_extension(".json"), readFileBytes(labelFile));
            } else if (captions.empty()) {
                writeFileAtomically(fs::path(out).replace_extension(".json"),
                                    nlohmann::json{{"content", options.defaultContent}}.dump(2) + "\n");
            }
            report.takes.push_back(imported);
        } catch (const Error& e) {
            report.skipped.push_back({relative.generic_string(), e.what()});
        }
    }
    if (report.takes.empty()) {
        std::string reasons;
        for (size_t i = 0; i < report.skipped.size() && i < 5; ++i)
            reasons += (i ? "; " : " (") + report.skipped[i].path + ": " + report.skipped[i].reason;
        if (report.skipped.size() > 5) reasons += "; " + std::to_string(report.skipped.size() - 5) + " more";
        if (!reasons.empty()) reasons += ")";
        throw Error(options.source.string() + ": no take could be imported" + (takes.empty() ? " (no .bvh file in it)" : reasons));
    }
    staged.commit();
    return report;
}

}  // namespace momask::timeline
