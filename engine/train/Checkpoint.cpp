#include "engine/train/Checkpoint.h"

#include <cmath>

#include "engine/model/JsonFields.h"
#include "engine/model/TensorIO.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStateFile = "state.json";
constexpr const char* kOptimizerFile = "optimizer.safetensors";

double numberFrom(model::JsonFields& f, const std::string& key) {
    return f.has(key) && !f.get<nlohmann::json>(key).is_null() ? f.get<double>(key) : NAN;
}

torch::optim::AdamWParamState* adamState(const torch::optim::AdamW& optimizer, const torch::Tensor& parameter) {
    const auto& state = optimizer.state();
    const auto found = state.find(c10::guts::to_string(parameter.unsafeGetTensorImpl()));
    return found == state.end() ? nullptr : static_cast<torch::optim::AdamWParamState*>(found->second.get());
}

SafeTensorsFile optimizerTensors(const torch::optim::AdamW& optimizer) {
    SafeTensorsFile file;
    const auto& parameters = optimizer.param_groups().at(0).params();
    std::vector<int64_t> steps;
    for (size_t i = 0; i < parameters.size(); ++i) {
        const torch::optim::AdamWParamState* s = adamState(optimizer, parameters[i]);
        steps.push_back(s ? s->step() : -1);
        if (!s) continue;
        file.tensors.emplace("exp_avg." + std::to_string(i), model::toRaw(s->exp_avg()));
        file.tensors.emplace("exp_avg_sq." + std::to_string(i), model::toRaw(s->exp_avg_sq()));
    }
    file.tensors.emplace("step", model::toRaw(torch::tensor(steps, torch::kInt64)));
    return file;
}

const RawTensor& tensorIn(const SafeTensorsFile& file, const std::string& name, const fs::path& path) {
    const auto found = file.tensors.find(name);
    if (found == file.tensors.end()) throw errorAt(path.string(), 0, "missing tensor '" + name + "'");
    return found->second;
}

void loadOptimizer(torch::optim::AdamW& optimizer, const fs::path& path) {
    const SafeTensorsFile file = readSafeTensors(path);
    const auto& parameters = optimizer.param_groups().at(0).params();
    const torch::Tensor steps = model::toTorch(tensorIn(file, "step", path));
    if (steps.dim() != 1 || steps.size(0) != static_cast<int64_t>(parameters.size()))
        throw errorAt(path.string(), 0, "tensor 'step' has shape " + model::shapeString(steps.sizes()) + ", expected [" +
                                            std::to_string(parameters.size()) + "] (one per parameter)");
    auto& state = optimizer.state();
    for (size_t i = 0; i < parameters.size(); ++i) {
        const int64_t step = steps[static_cast<int64_t>(i)].item<int64_t>();
        const std::string key = c10::guts::to_string(parameters[i].unsafeGetTensorImpl());
        state.erase(key);
        if (step < 0) continue;
        auto s = std::make_unique<torch::optim::AdamWParamState>();
        s->step(step);
        const auto moment = [&](const std::string& prefix) {
            const std::string tensorName = prefix + std::to_string(i);
            const torch::Tensor t = model::toTorch(tensorIn(file, tensorName, path));
            if (!t.sizes().equals(parameters[i].sizes()))
                throw errorAt(path.string(), 0, "tensor '" + tensorName + "' has shape " + model::shapeString(t.sizes()) +
                                                    ", expected " + model::shapeString(parameters[i].sizes()));
            return t.to(parameters[i].options());
        };
        s->exp_avg(moment("exp_avg."));
        s->exp_avg_sq(moment("exp_avg_sq."));
        state[key] = std::move(s);
    }
}

}  // namespace

nlohmann::json CheckpointState::toJson() const {
    return {{"stage", stage},
            {"step", step},
            {"val_loss", model::numberOrNull(valLoss)},
            {"val_metrics", valMetrics},
            {"best_val_loss", model::numberOrNull(bestValLoss)},
            {"elapsed_seconds", elapsedSeconds},
            {"config", config},
            {"training", training}};
}

CheckpointState CheckpointState::fromJson(const nlohmann::json& json, const std::string& where) {
    model::JsonFields f(json, where);
    CheckpointState s;
    s.stage = f.get<std::string>("stage");
    s.step = f.get<int64_t>("step");
    s.valLoss = numberFrom(f, "val_loss");
    s.valMetrics = f.get<std::map<std::string, double>>("val_metrics");
    s.bestValLoss = numberFrom(f, "best_val_loss");
    s.elapsedSeconds = f.get<double>("elapsed_seconds");
    s.config = f.get<nlohmann::json>("config");
    s.training = f.get<nlohmann::json>("training");
    f.rejectUnknown();
    return s;
}

void saveCheckpoint(const fs::path& folder, const std::vector<NamedModule>& modules, const torch::optim::AdamW* optimizer,
                    const CheckpointState& state) {
    const fs::path temporary = fs::path(folder.string() + ".tmp");
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    fs::create_directories(temporary);
    for (const auto& [name, module] : modules) model::saveModule(*module, temporary / (name + ".safetensors"));
    if (optimizer) writeSafeTensors(optimizerTensors(*optimizer), temporary / kOptimizerFile);
    writeFileAtomically(temporary / kStateFile, state.toJson().dump(2) + "\n");
    fs::remove_all(folder);
    fs::rename(temporary, folder);
}

bool hasCheckpoint(const fs::path& folder) { return fs::is_regular_file(folder / kStateFile); }

CheckpointState readCheckpointState(const fs::path& folder) {
    const fs::path file = folder / kStateFile;
    if (!fs::is_regular_file(file)) throw Error(file.string() + ": no checkpoint here");
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(readFileBytes(file));
    } catch (const nlohmann::json::exception& e) {
        throw Error(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    return CheckpointState::fromJson(json, file.string());
}

void loadCheckpoint(const fs::path& folder, const std::vector<NamedModule>& modules, torch::optim::AdamW* optimizer) {
    for (const auto& [name, module] : modules) model::loadModule(*module, folder / (name + ".safetensors"));
    if (optimizer && fs::is_regular_file(folder / kOptimizerFile)) loadOptimizer(*optimizer, folder / kOptimizerFile);
}

}  // namespace momask::train
