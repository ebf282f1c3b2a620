// Data-parallel training (engine/train/DataParallel.h) with real processes: each test starts this
// test binary again as N ranks (the hidden DataParallelRank.DISABLED_Trains, driven by the
// environment as torchrun would drive `momask train`), on 127.0.0.1 with a free port, and compares
// what they leave on disk with a one-process run: on a toy regression (RowTask) and on the tiny
// transformer stage of the trainer tests (TransformerRun); and a fine-tune over two ranks (FineTuneRun).
#include "engine/train/DataParallel.h"
#include "engine/train/TrainingLoop.h"
#include "engine/train/TrainingTask.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TextTestCorpus.h"
#include "TrainerTestData.h"
#include "engine/model/TensorIO.h"
#include "engine/train/Checkpoint.h"
#include "engine/train/FineTune.h"
#include "engine/train/TransformerTrainer.h"
#include "engine/util/Error.h"

extern char** environ;

namespace momask::train {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 6, kGlobalRows = 16;

// Noisy regression y = f(x) whose batch row g of step s is drawn from (s, g) alone, so that a rank's
// shard of a global batch holds exactly the rows a one-process run draws for it (the loss is a mean
// over rows). No dropout: nothing depends on which rank draws. The initial weights depend on
// `initSeed`, so that ranks start apart and the loop has to broadcast rank 0's.
class RowTask : public TrainingTask {
public:
    RowTask(uint64_t initSeed, int rowsPerRank)
        : net_(torch::nn::Sequential(torch::nn::Linear(kWidth, 16), torch::nn::Tanh(), torch::nn::Linear(16, 1))),
          rowsPerRank_(rowsPerRank) {
        torch::manual_seed(initSeed);
        for (auto& p : net_->parameters()) torch::nn::init::normal_(p, 0.0, 0.3);
    }
    std::string stage() const override { return "rows"; }
    std::vector<NamedModule> modules() override { return {{"net", net_.ptr()}}; }
    std::vector<torch::Tensor> parameters() override { return net_->parameters(); }
    StepLoss trainStep(int64_t step, uint64_t, const BatchShard& shard) override {
        if (step == killAtStep) ::raise(killSignal);
        std::vector<torch::Tensor> rows;
        for (int64_t g = shard.firstRow(rowsPerRank_); g < shard.firstRow(rowsPerRank_) + rowsPerRank_; ++g) {
            torch::Generator generator = at::detail::createCPUGenerator(static_cast<uint64_t>(step) * 100003u + static_cast<uint64_t>(g));
            rows.push_back(torch::randn({kWidth}, generator));
        }
        const torch::Tensor x = torch::stack(rows);
        return {torch::mse_loss(net_->forward(x), target(x)), {{"row_mean", x.mean().item<double>()}}};
    }
    Validation validate() override {
        torch::Generator generator = at::detail::createCPUGenerator(99);
        const torch::Tensor x = torch::randn({64, kWidth}, generator);
        return {torch::mse_loss(net_->forward(x), target(x)).item<double>(), {}};
    }
    nlohmann::json config() const override { return {{"width", kWidth}}; }

    torch::Tensor flatParameters() {
        std::vector<torch::Tensor> flat;
        for (const auto& p : net_->parameters()) flat.push_back(p.detach().flatten());
        return torch::cat(flat);
    }

    int64_t killAtStep = -1;
    int killSignal = SIGKILL;

private:
    static torch::Tensor target(const torch::Tensor& x) { return torch::sin(x.sum(1, true)) - 0.5 * x.narrow(1, 0, 1); }

    torch::nn::Sequential net_;
    int rowsPerRank_;
};

// The transformer stage of TransformerTrainerTest on token crops (the path `momask train transformer`
// takes), built alike by the test and by every rank: the frozen tokenizer and the caption vocabulary
// from the files prepare() writes once (a rank must not draw its own), the transformer and text
// encoder from one seed (the loop gives every rank rank 0's anyway), no dropout anywhere.
struct TransformerRun {
    static constexpr int kGlobalCrops = 8;

    test::TrainerData t = test::trainerData();
    model::MotionTokenizer tokenizer{test::tinyTrainerTokenizer()};
    std::unique_ptr<TokenCrops> train, val;
    std::unique_ptr<TransformerTrainer> trainer;

    static void prepare(const fs::path& dir) {
        test::TrainerData t = test::trainerData();
        torch::manual_seed(31);
        model::MotionTokenizer tokenizer(test::tinyTrainerTokenizer());
        test::initialiseCodebook(tokenizer, t.data);
        model::saveModule(*tokenizer, dir / "tokenizer.safetensors");
        test::trainTestTokenizer(dir, 120, "captions.model");
    }

    TransformerRun(const fs::path& dir, const TrainingOptions& options) {
        model::loadModule(*tokenizer, dir / "tokenizer.safetensors");
        tokenizer->eval();
        const model::SentencePiece pieces = model::SentencePiece::load(dir / "captions.model");
        TokenCropOptions crops;
        crops.threads = 1;
        train = std::make_unique<TokenCrops>(t.data.train, t.data.stats, *t.codec, tokenizer, crops, "train");
        val = std::make_unique<TokenCrops>(t.data.val, t.data.stats, *t.codec, tokenizer, crops, "val");
        torch::manual_seed(32);
        model::TextEncoder text(test::tinyTrainerText(pieces.vocabSize()), pieces);
        trainer = std::make_unique<TransformerTrainer>(test::tinyTrainerTransformer(tokenizer->config(), 32), tokenizer, text, t.data,
                                                       options, ReplayClips{}, CropSets{train.get(), val.get()});
    }

    torch::Tensor flatParameters() {
        std::vector<torch::Tensor> flat;
        for (const auto& p : trainer->parameters()) flat.push_back(p.detach().flatten());
        return torch::cat(flat);
    }
};

// `momask finetune` of a tiny base model (TinyStageOverrides.h) on the synthetic takes, into
// DIR/tuned: prepare() writes the base model and both datasets once; request() is what every rank
// (and the test) passes to fineTune, 4 steps of 2 clips per rank, half of them replayed base data.
struct FineTuneRun {
    static void prepare(const fs::path& dir) {
        test::writeDatasetFolder(dir / "base-data", test::trainerDataset());
        test::writeDatasetFolder(dir / "local-data", test::trainerDataset(80));
        test::trainTinyModel(dir / "base-data", dir / "base", 1);
    }

    static FineTuneRequest request(const fs::path& dir) {
        FineTuneRequest r;
        r.base = dir / "base";
        r.data = dir / "local-data";
        r.out = dir / "tuned";
        r.replay = dir / "base-data";
        r.replayShare = 0.5;
        r.steps = 4;
        r.minutes = 0;
        r.learningRate = 1e-3;
        r.threads = 1;
        r.batchSize = 2;
        r.console = nullptr;
        return r;
    }
};

TrainingOptions transformerOptions(int ranks) {
    TrainingOptions o;
    o.steps = 20;
    o.batchSize = TransformerRun::kGlobalCrops / ranks;   // per rank
    o.learningRate = 3e-3;
    o.warmupSteps = 5;
    o.logEvery = 1;
    o.validateEvery = 10;
    o.validationBatches = 1;
    o.threads = 1;
    return o;
}

TrainingOptions rowOptions(int64_t steps, int ranks) {
    TrainingOptions o;
    o.steps = steps;
    o.batchSize = kGlobalRows / ranks;   // per rank
    o.learningRate = 1e-2;
    o.warmupSteps = 5;
    o.logEvery = 1;
    o.validateEvery = 5;
    o.threads = 1;
    return o;
}

void writeTensor(const torch::Tensor& t, const fs::path& path) {
    std::ofstream out(path, std::ios::binary);
    const torch::Tensor c = t.contiguous();
    out.write(reinterpret_cast<const char*>(c.data_ptr<float>()), static_cast<std::streamsize>(c.numel() * sizeof(float)));
}

torch::Tensor readTensor(const fs::path& path, int64_t count) {
    std::ifstream in(path, std::ios::binary);
    torch::Tensor t = torch::empty({count}, torch::kFloat32);
    in.read(reinterpret_cast<char*>(t.data_ptr<float>()), static_cast<std::streamsize>(count * sizeof(float)));
    return in ? t : torch::Tensor();
}

// The "loss" of every progress record of log.jsonl, in step order.
std::vector<double> lossCurve(const fs::path& log) {
    std::vector<double> losses;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
        const nlohmann::json record = nlohmann::json::parse(line);
        if (record.contains("loss")) losses.push_back(record.at("loss").get<double>());
    }
    return losses;
}

std::string fileText(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    socklen_t size = sizeof address;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0)
        throw Error("cannot find a free port");
    ::close(fd);
    return ntohs(address.sin_port);
}

struct RankExit {
    int status = 0;          // waitpid's
    double seconds = 0.0;    // from the start of all ranks to this one's exit
    std::string output;      // its stdout and stderr
    bool exited(int code) const { return WIFEXITED(status) && WEXITSTATUS(status) == code; }
};

// Starts `ranks` ranks of this binary's worker test with `extra` environment per rank, waits up
// to `limit` seconds for all (then kills the rest; a rank that stopped itself is killed once all
// others have ended), and returns how each ended.
std::vector<RankExit> runRanks(const fs::path& dir, int ranks, const std::vector<std::vector<std::string>>& extra, double limit) {
    const int port = freePort();
    const std::string executable = fs::read_symlink("/proc/self/exe").string();
    std::vector<pid_t> pids;
    const auto start = Clock::now();
    for (int r = 0; r < ranks; ++r) {
        std::vector<std::string> environment;
        for (char** e = environ; *e; ++e) environment.emplace_back(*e);
        for (const std::string& e : {"RANK=" + std::to_string(r), "WORLD_SIZE=" + std::to_string(ranks), "LOCAL_RANK=" + std::to_string(r),
                                     std::string("MASTER_ADDR=127.0.0.1"), "MASTER_PORT=" + std::to_string(port), "MOMASK_TEST_DP_DIR=" + dir.string()})
            environment.push_back(e);
        for (const std::string& e : extra[static_cast<size_t>(r)]) environment.push_back(e);
        std::vector<std::string> args = {executable, "--gtest_filter=DataParallelRank.DISABLED_Trains", "--gtest_also_run_disabled_tests"};
        std::vector<char*> argv, envp;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        for (std::string& e : environment) envp.push_back(e.data());
        envp.push_back(nullptr);
        const std::string log = (dir / ("rank-" + std::to_string(r) + ".log")).string();
        posix_spawn_file_actions_t files;
        posix_spawn_file_actions_init(&files);
        posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&files, 1, 2);
        pid_t pid = 0;
        if (posix_spawn(&pid, executable.c_str(), &files, nullptr, argv.data(), envp.data()) != 0) throw Error("cannot start a rank");
        posix_spawn_file_actions_destroy(&files);
        pids.push_back(pid);
    }
    std::vector<RankExit> exits(static_cast<size_t>(ranks));
    std::vector<bool> done(static_cast<size_t>(ranks), false), stopped(static_cast<size_t>(ranks), false);
    for (int left = ranks, stoppedCount = 0; left > 0;) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        const bool killAll = elapsed > limit || (stoppedCount > 0 && stoppedCount == left);
        for (int r = 0; r < ranks; ++r) {
            const size_t i = static_cast<size_t>(r);
            if (done[i]) continue;
            if (killAll) ::kill(pids[i], SIGKILL);
            int status = 0;
            if (::waitpid(pids[i], &status, killAll ? 0 : WNOHANG | WUNTRACED) != pids[i]) continue;
            if (WIFSTOPPED(status)) {
                stopped[i] = true;
                ++stoppedCount;
                continue;
            }
            exits[i].status = status;
            if (!stopped[i]) exits[i].seconds = elapsed;
            else --stoppedCount;
            done[i] = true;
            --left;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (int r = 0; r < ranks; ++r) exits[static_cast<size_t>(r)].output = fileText(dir / ("rank-" + std::to_string(r) + ".log"));
    return exits;
}

std::string describe(const std::vector<RankExit>& exits) {
    std::string text;
    for (size_t r = 0; r < exits.size(); ++r)
        text += "rank " + std::to_string(r) + " (status " + std::to_string(exits[r].status) + "):\n" + exits[r].output + "\n";
    return text;
}

// One rank: trains RowTask (weights from seed 3 + RANK) in MOMASK_TEST_DP_DIR/run for
// MOMASK_TEST_DP_STEPS steps (resuming with MOMASK_TEST_DP_RESUME=1), writes its final weights
// to params-RANK.bin and exits 0, or prints the error and exits 3. MOMASK_TEST_DP_KILL_AT=S:
// the rank sends itself MOMASK_TEST_DP_SIGNAL (default SIGKILL) at step S. With
// MOMASK_TEST_DP_TASK=transformer it trains TransformerRun (from the files in MOMASK_TEST_DP_DIR) instead.
TEST(DataParallelRank, DISABLED_Trains) {
    const char* folder = std::getenv("MOMASK_TEST_DP_DIR");
    if (!folder) GTEST_SKIP() << "started by the DataParallel tests only";
    const auto number = [](const char* name, int64_t fallback) {
        const char* value = std::getenv(name);
        return value ? std::stoll(value) : fallback;
    };
    int code = 0;
    try {
        const std::optional<DistributedLaunch> launch = DistributedLaunch::fromEnvironment();
        DataParallel parallel(*launch);
        LoopControl control = test::quietLoop(fs::path(folder) / "run");
        control.parallel = &parallel;
        const char* taskName = std::getenv("MOMASK_TEST_DP_TASK");
        if (taskName && std::string(taskName) == "finetune") {
            FineTuneRequest request = FineTuneRun::request(folder);
            request.parallel = &parallel;
            const FineTuneReport report = fineTune(request);
            std::printf("fine-tuned to step %lld\n", static_cast<long long>(report.stage.result.step));
            std::fflush(stdout);
            std::_Exit(0);
        }
        if (taskName && std::string(taskName) == "transformer") {
            TransformerRun run(folder, transformerOptions(launch->worldSize));
            TrainingLoop(transformerOptions(launch->worldSize), control).run(*run.trainer);
            writeTensor(run.flatParameters(), fs::path(folder) / ("params-" + std::to_string(launch->rank) + ".bin"));
            std::fflush(stdout);
            std::_Exit(0);
        }
        const TrainingOptions options = rowOptions(number("MOMASK_TEST_DP_STEPS", 20), launch->worldSize);
        RowTask task(3 + static_cast<uint64_t>(launch->rank), options.batchSize);
        task.killAtStep = number("MOMASK_TEST_DP_KILL_AT", -1);
        task.killSignal = static_cast<int>(number("MOMASK_TEST_DP_SIGNAL", SIGKILL));
        control.resume = number("MOMASK_TEST_DP_RESUME", 0) == 1;
        TrainingLoop(options, control).run(task);
        writeTensor(task.flatParameters(), fs::path(folder) / ("params-" + std::to_string(launch->rank) + ".bin"));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rank error: %s\n", e.what());
        code = 3;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(code);
}

// The one-process run of 20 steps at the same global batch (kGlobalRows rows), in `folder`;
// cancelled after `stopAfter` steps when given.
torch::Tensor oneProcessRun(const fs::path& folder, int64_t stopAfter = -1) {
    RowTask task(3, kGlobalRows);
    std::atomic<bool> cancel{false};
    LoopControl control = test::quietLoop(folder, [&](const TrainingProgress& p) {
        if (p.step == stopAfter) cancel = true;
    });
    control.cancel = &cancel;
    TrainingLoop(rowOptions(20, 1), control).run(task);
    return task.flatParameters();
}

// Two ranks of kGlobalRows / 2 rows against one process of kGlobalRows rows (RowTask's shards are
// exactly its rows): the same loss at every step, and the same weights at the end, within float32
// rounding (the mean of two half-batch means is not summed in the same order as one mean, and Adam
// carries the ~1e-7 relative differences on through 20 steps); and the two ranks' weights equal
// bit for bit (one all-reduce gives both the same averaged gradients).
TEST(DataParallel, TwoRanksFollowTheOneProcessLossCurveWithIdenticalWeights) {
    const fs::path dir = test::scratchDir();
    const torch::Tensor single = oneProcessRun(dir / "single");
    const std::vector<RankExit> exits = runRanks(dir, 2, {{}, {}}, 50.0);
    ASSERT_TRUE(exits[0].exited(0) && exits[1].exited(0)) << describe(exits);

    const std::vector<double> expected = lossCurve(dir / "single" / "log.jsonl"), got = lossCurve(dir / "run" / "log.jsonl");
    ASSERT_EQ(expected.size(), 20u);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t s = 0; s < got.size(); ++s) EXPECT_NEAR(got[s], expected[s], 1e-5 * std::abs(expected[s]) + 1e-7) << "step " << s + 1;
    const auto meanOf = [&](size_t first) { return (got[first] + got[first + 1] + got[first + 2] + got[first + 3] + got[first + 4]) / 5; };
    EXPECT_LT(meanOf(15), meanOf(0)) << "it learnt";

    const torch::Tensor rank0 = readTensor(dir / "params-0.bin", single.numel()), rank1 = readTensor(dir / "params-1.bin", single.numel());
    ASSERT_TRUE(rank0.defined() && rank1.defined());
    EXPECT_TRUE(torch::equal(rank0, rank1)) << "ranks differ by up to " << (rank0 - rank1).abs().max().item<double>();
    EXPECT_LT((rank0 - single).abs().max().item<double>(), 1e-4);
    EXPECT_NE(fileText(dir / "run" / "log.jsonl").find("allreduce_ms"), std::string::npos);
}

// The same on the tiny transformer stage: 2 ranks of 4 token crops against one process of 8, 20
// steps. The corruption is drawn for the whole global batch from the seed the ranks share
// (BatchShard::batchSeed) and each rank's loss scaled by its share of the mask
// (MaskedTransformer::trainingLoss), so the loss curves agree to float rounding (measured: 2e-7 of the
// loss; 6e-6 in the weights after 20 steps), as RowTask's do.
TEST(DataParallel, TwoRanksTrainTheTinyTransformerLikeOneProcess) {
    const fs::path dir = test::scratchDir();
    TransformerRun::prepare(dir);
    TransformerRun single(dir, transformerOptions(1));
    TrainingLoop(transformerOptions(1), test::quietLoop(dir / "single")).run(*single.trainer);
    const torch::Tensor expectedWeights = single.flatParameters();
    const std::vector<RankExit> exits =
        runRanks(dir, 2, {{"MOMASK_TEST_DP_TASK=transformer"}, {"MOMASK_TEST_DP_TASK=transformer"}}, 120.0);
    ASSERT_TRUE(exits[0].exited(0) && exits[1].exited(0)) << describe(exits);

    const std::vector<double> expected = lossCurve(dir / "single" / "log.jsonl"), got = lossCurve(dir / "run" / "log.jsonl");
    ASSERT_EQ(expected.size(), 20u);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t s = 0; s < got.size(); ++s) EXPECT_NEAR(got[s], expected[s], 1e-5 * std::abs(expected[s])) << "step " << s + 1;
    EXPECT_LT(got.back(), got.front()) << "it learnt";
    const torch::Tensor rank0 = readTensor(dir / "params-0.bin", expectedWeights.numel());
    const torch::Tensor rank1 = readTensor(dir / "params-1.bin", expectedWeights.numel());
    ASSERT_TRUE(rank0.defined() && rank1.defined());
    EXPECT_TRUE(torch::equal(rank0, rank1)) << "ranks differ by up to " << (rank0 - rank1).abs().max().item<double>();
    EXPECT_LT((rank0 - expectedWeights).abs().max().item<double>(), 1e-4);
}

// `momask finetune` over 2 ranks: rank 0 stages OUT and announces it, both train in it (the log has
// the all-reduce), rank 0 alone measures, writes MODEL.md (naming the ranks) and renames the partial
// folder; nothing else is left beside OUT. (The clip path corrupts each rank's rows from its own seed,
// so the curve equals a one-process run's in distribution, not step by step as the crop path's does.)
TEST(DataParallel, FineTunesOverTwoRanksIntoOneModelDirectory) {
    const fs::path dir = test::scratchDir();
    FineTuneRun::prepare(dir);
    const std::vector<RankExit> exits =
        runRanks(dir, 2, {{"MOMASK_TEST_DP_TASK=finetune"}, {"MOMASK_TEST_DP_TASK=finetune"}}, 240.0);
    ASSERT_TRUE(exits[0].exited(0) && exits[1].exited(0)) << describe(exits);
    EXPECT_NE(exits[1].output.find("fine-tuned to step 4"), std::string::npos) << describe(exits);

    const fs::path out = dir / "tuned";
    ASSERT_TRUE(fs::is_regular_file(out / "MODEL.md")) << describe(exits);
    EXPECT_NE(fileText(out / "MODEL.md").find("2 x 2 clips (data-parallel over 2 ranks)"), std::string::npos) << fileText(out / "MODEL.md");
    EXPECT_NE(fileText(out / "transformer.safetensors"), fileText(dir / "base" / "transformer.safetensors")) << "it trained";
    EXPECT_EQ(readCheckpointState(out / "training" / "transformer" / "latest").step, 4);
    EXPECT_NE(fileText(out / "training" / "transformer" / "log.jsonl").find("allreduce_ms"), std::string::npos);
    for (const fs::directory_entry& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".tuned"), std::string::npos) << "left behind: " << entry.path();
}

// A run of 10 steps in one process resumed to 20 with two ranks ends where 20 uninterrupted steps do.
TEST(DataParallel, ResumesAtAnotherWorldSize) {
    const fs::path dir = test::scratchDir();
    const torch::Tensor uninterrupted = oneProcessRun(dir / "single");
    oneProcessRun(dir / "run", 10);
    ASSERT_EQ(readCheckpointState(dir / "run" / "latest").step, 10);
    const std::vector<RankExit> exits = runRanks(dir, 2, {{"MOMASK_TEST_DP_RESUME=1"}, {"MOMASK_TEST_DP_RESUME=1"}}, 50.0);
    ASSERT_TRUE(exits[0].exited(0) && exits[1].exited(0)) << describe(exits);
    const torch::Tensor rank1 = readTensor(dir / "params-1.bin", uninterrupted.numel());
    ASSERT_TRUE(rank1.defined());
    EXPECT_LT((rank1 - uninterrupted).abs().max().item<double>(), 1e-4);
    EXPECT_EQ(readCheckpointState(dir / "run" / "latest").step, 20);
}

// A rank killed at step 13 (after the step-10 checkpoint): the other stops with an error naming it
// within the 5-s collective timeout plus the 1.5-s heartbeat watch (and 10 s for starting both ranks
// and their 12 steps on a busy machine), exits non-zero, and the
// checkpoint on disk is the step-10 one and loads.
void expectLostRankNamed(int killed, int signal, const std::string& expectedName) {
    const fs::path dir = test::scratchDir();
    std::vector<std::vector<std::string>> extra(2, {"MOMASK_TEST_DP_STEPS=40", "MOMASK_DIST_TIMEOUT_SECONDS=5"});
    extra[static_cast<size_t>(killed)].push_back("MOMASK_TEST_DP_KILL_AT=12");
    extra[static_cast<size_t>(killed)].push_back("MOMASK_TEST_DP_SIGNAL=" + std::to_string(signal));
    const std::vector<RankExit> exits = runRanks(dir, 2, extra, 25.0);
    const RankExit& survivor = exits[static_cast<size_t>(1 - killed)];
    EXPECT_TRUE(survivor.exited(3)) << describe(exits);
    EXPECT_LT(survivor.seconds, 5.0 + 1.5 + 10.0) << describe(exits);
    EXPECT_NE(survivor.output.find(expectedName), std::string::npos) << describe(exits);

    EXPECT_FALSE(fs::exists(dir / "run" / "latest.tmp"));
    EXPECT_EQ(readCheckpointState(dir / "run" / "latest").step, 10);
    RowTask loaded(7, kGlobalRows);
    EXPECT_NO_THROW(loadCheckpoint(dir / "run" / "latest", loaded.modules(), nullptr));
}

TEST(DataParallel, AKilledRankIsNamedAndTheCheckpointLoads) {
    expectLostRankNamed(1, SIGKILL, "rank 1 stopped (killed, crashed or hung)");
}

TEST(DataParallel, ALostRankZeroIsNamedByTheOthers) {
    expectLostRankNamed(0, SIGKILL, "rank 0 stopped (killed, crashed or hung)");
}

// A rank that hangs (stopped, not dead: its sockets stay open) is found by the collective timeout.
TEST(DataParallel, AHungRankIsNamedAfterTheTimeout) {
    expectLostRankNamed(1, SIGSTOP, "rank 1 stopped (killed, crashed or hung)");
}

TEST(DataParallel, TheLaunchEnvironmentIsCheckedByName) {
    const auto launchWith = [](const std::vector<std::pair<const char*, const char*>>& variables) {
        for (const char* name : {"RANK", "WORLD_SIZE", "LOCAL_RANK", "MASTER_ADDR", "MASTER_PORT", "MOMASK_DIST_TIMEOUT_SECONDS"})
            ::unsetenv(name);
        for (const auto& [name, value] : variables) ::setenv(name, value, 1);
        std::string error = test::errorOf([] { DistributedLaunch::fromEnvironment(); });
        for (const char* name : {"RANK", "WORLD_SIZE", "LOCAL_RANK", "MASTER_ADDR", "MASTER_PORT", "MOMASK_DIST_TIMEOUT_SECONDS"})
            ::unsetenv(name);
        return error;
    };
    EXPECT_EQ(launchWith({}), "(no error)");
    EXPECT_FALSE(DistributedLaunch::fromEnvironment().has_value());
    EXPECT_EQ(launchWith({{"RANK", "0"}, {"WORLD_SIZE", "1"}}), "(no error)");
    EXPECT_NE(launchWith({{"RANK", "2"}, {"WORLD_SIZE", "2"}}).find("RANK=2: must be below WORLD_SIZE=2"), std::string::npos);
    EXPECT_NE(launchWith({{"RANK", "x"}, {"WORLD_SIZE", "2"}}).find("RANK=x: not an integer"), std::string::npos);
    EXPECT_NE(launchWith({{"RANK", "0"}}).find("WORLD_SIZE: not set"), std::string::npos);
    EXPECT_NE(launchWith({{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"MASTER_PORT", "29500"}}).find("MASTER_ADDR: not set"), std::string::npos);
    EXPECT_NE(launchWith({{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"MASTER_ADDR", "127.0.0.1"}, {"MASTER_PORT", "70000"}})
                  .find("MASTER_PORT=70000: must be in [1, 65535]"),
              std::string::npos);
    EXPECT_NE(launchWith({{"RANK", "1"}, {"WORLD_SIZE", "2"}, {"MASTER_ADDR", "h"}, {"MASTER_PORT", "1"}, {"MOMASK_DIST_TIMEOUT_SECONDS", "0"}})
                  .find("MOMASK_DIST_TIMEOUT_SECONDS=0"),
              std::string::npos);
}

}  // namespace
}  // namespace momask::train
