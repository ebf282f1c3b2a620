#include "engine/train/DataParallel.h"

// The one file that includes c10d: Debian's libtorch is built with Gloo, but its headers hide the
// Gloo process group behind this macro.
#define USE_C10D_GLOO 1
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include "engine/util/Error.h"

namespace momask::train {

namespace {

constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(500);
constexpr auto kHeartbeatWatch = std::chrono::milliseconds(1500);   // > 2 periods: a live rank beats in between

std::string heartbeatKey(int rank) { return "momask/heartbeat/" + std::to_string(rank); }
std::string failedKey(int rank) { return "momask/failed/" + std::to_string(rank); }
std::string announcementKey(const std::string& key, int rank) { return "momask/announce/" + key + "/" + std::to_string(rank); }

std::optional<std::string> variable(const char* name) {
    const char* value = std::getenv(name);
    if (!value) return std::nullopt;
    return std::string(value);
}

int64_t integerVariable(const char* name, int64_t low, int64_t high) {
    const std::optional<std::string> text = variable(name);
    if (!text) throw Error(std::string(name) + ": not set (a distributed launch needs RANK, WORLD_SIZE, MASTER_ADDR and MASTER_PORT)");
    size_t used = 0;
    int64_t value = 0;
    try {
        value = std::stoll(*text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text->size())
        throw Error(std::string(name) + "=" + *text + ": not an integer");
    if (value < low || value > high)
        throw Error(std::string(name) + "=" + *text + ": must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
    return value;
}

// The rank's connection to the store (rank 0 also starts it); `joining`: counted among the
// worldSize workers the store waits for (the main connection of each rank, not the heartbeat's).
c10::intrusive_ptr<c10d::TCPStore> connect(const DistributedLaunch& launch, bool joining) {
    c10d::TCPStoreOptions options;
    options.port = static_cast<std::uint16_t>(launch.masterPort);
    options.isServer = joining && launch.rank == 0;
    options.numWorkers = joining ? c10::optional<std::size_t>(static_cast<std::size_t>(launch.worldSize)) : c10::nullopt;
    options.waitWorkers = joining;
    options.timeout = launch.timeout;
    return c10::make_intrusive<c10d::TCPStore>(launch.masterAddress, options);
}

std::shared_ptr<::gloo::transport::Device> glooDevice(const DistributedLaunch& launch) {
    if (const std::optional<std::string> name = variable("GLOO_SOCKET_IFNAME"))
        return c10d::ProcessGroupGloo::createDeviceForInterface(*name);
    if (launch.masterAddress == "127.0.0.1" || launch.masterAddress == "localhost")
        return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
    return c10d::ProcessGroupGloo::createDefaultDevice();
}

}  // namespace

std::optional<DistributedLaunch> DistributedLaunch::fromEnvironment() {
    if (!variable("RANK") && !variable("WORLD_SIZE")) return std::nullopt;
    DistributedLaunch launch;
    launch.worldSize = static_cast<int>(integerVariable("WORLD_SIZE", 1, 4096));
    launch.rank = static_cast<int>(integerVariable("RANK", 0, 4095));
    if (launch.rank >= launch.worldSize)
        throw Error("RANK=" + std::to_string(launch.rank) + ": must be below WORLD_SIZE=" + std::to_string(launch.worldSize));
    if (launch.worldSize == 1) return std::nullopt;
    launch.localRank = variable("LOCAL_RANK") ? static_cast<int>(integerVariable("LOCAL_RANK", 0, launch.worldSize - 1)) : launch.rank;
    const std::optional<std::string> address = variable("MASTER_ADDR");
    if (!address || address->empty()) throw Error("MASTER_ADDR: not set (the host of rank 0)");
    launch.masterAddress = *address;
    launch.masterPort = static_cast<int>(integerVariable("MASTER_PORT", 1, 65535));
    if (variable("MOMASK_DIST_TIMEOUT_SECONDS"))
        launch.timeout = std::chrono::seconds(integerVariable("MOMASK_DIST_TIMEOUT_SECONDS", 1, 86400));
    return launch;
}

struct DataParallel::Group {
    DistributedLaunch launch;
    c10::intrusive_ptr<c10d::TCPStore> store;       // the main thread's connection
    c10::intrusive_ptr<c10d::TCPStore> beatStore;   // the heartbeat thread's own connection
    c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
    std::thread heartbeat;
    std::mutex mutex;
    std::condition_variable wake;
    bool stopping = false;

    void beat() {
        std::unique_lock<std::mutex> lock(mutex);
        while (!stopping) {
            lock.unlock();
            try {
                beatStore->add(heartbeatKey(launch.rank), 1);
            } catch (const std::exception&) {
                // The store (rank 0) is gone: the next collective or lostRanks() reports it.
            }
            lock.lock();
            wake.wait_for(lock, kHeartbeatPeriod, [this] { return stopping; });
        }
    }

    std::vector<int64_t> heartbeats() {
        std::vector<int64_t> counts;
        for (int r = 0; r < launch.worldSize; ++r) counts.push_back(store->add(heartbeatKey(r), 0));
        return counts;
    }

    // "rank 1 stopped (killed, crashed or hung)", or why no rank could be named.
    std::string lostRanks() {
        try {
            const std::vector<int64_t> before = heartbeats();
            std::this_thread::sleep_for(kHeartbeatWatch);
            const std::vector<int64_t> after = heartbeats();
            std::string failed, silent;
            for (int r = 0; r < launch.worldSize; ++r) {
                if (r == launch.rank) continue;
                if (store->check({failedKey(r)})) failed += (failed.empty() ? "" : ", ") + std::to_string(r);
                else if (after[static_cast<size_t>(r)] == before[static_cast<size_t>(r)])
                    silent += (silent.empty() ? "" : ", ") + std::to_string(r);
            }
            std::string text;
            if (!failed.empty()) text = "rank " + failed + " failed with an error of its own";
            if (!silent.empty()) text += (text.empty() ? "" : "; ") + ("rank " + silent + " stopped (killed, crashed or hung)");
            return text.empty() ? "every rank's heartbeat is alive: one is stuck inside a step" : text;
        } catch (const std::exception&) {
            return "rank 0 stopped (killed, crashed or hung): its store at " + launch.masterAddress + ":" +
                   std::to_string(launch.masterPort) + " does not answer";
        }
    }

    [[noreturn]] void fail(const std::string& what, const std::exception& cause) {
        const std::string lost = lostRanks();
        std::string detail = cause.what();
        if (const size_t newline = detail.find('\n'); newline != std::string::npos) detail.resize(newline);
        throw Error("distributed training, rank " + std::to_string(launch.rank) + " of " + std::to_string(launch.worldSize) +
                    ": " + what + " failed: " + lost + " (timeout " + std::to_string(launch.timeout.count() / 1000) +
                    " s, MOMASK_DIST_TIMEOUT_SECONDS; c10d: " + detail + ")");
    }

    template <typename Run>
    void collective(const std::string& what, Run run) {
        try {
            run()->wait(launch.timeout);
        } catch (const Error&) {
            throw;
        } catch (const std::exception& e) {
            fail(what, e);
        }
    }
};

DataParallel::DataParallel(const DistributedLaunch& launch) : group_(std::make_unique<Group>()) {
    Group& g = *group_;
    g.launch = launch;
    const std::string where = launch.masterAddress + ":" + std::to_string(launch.masterPort);
    try {
        g.store = connect(launch, true);
        g.beatStore = connect(launch, false);
        auto options = c10d::ProcessGroupGloo::Options::create(launch.timeout);
        options->devices.push_back(glooDevice(launch));
        g.group = c10::make_intrusive<c10d::ProcessGroupGloo>(g.store, launch.rank, launch.worldSize, options);
    } catch (const std::exception& e) {
        std::string detail = e.what();
        if (const size_t newline = detail.find('\n'); newline != std::string::npos) detail.resize(newline);
        throw Error("distributed training, rank " + std::to_string(launch.rank) + " of " + std::to_string(launch.worldSize) +
                    ": cannot join the group at " + where + " within " + std::to_string(launch.timeout.count() / 1000) +
                    " s (every rank must start, with the same MASTER_ADDR, MASTER_PORT and WORLD_SIZE; c10d: " + detail + ")");
    }
    g.store->add(heartbeatKey(launch.rank), 1);
    g.heartbeat = std::thread([&g] { g.beat(); });
}

DataParallel::~DataParallel() {
    Group& g = *group_;
    if (std::uncaught_exceptions() > 0) {
        try {
            g.store->set(failedKey(g.launch.rank), std::vector<uint8_t>{1});
        } catch (const std::exception&) {
            // The store is gone as well; the others see this rank's heartbeat stop.
        }
    }
    {
        std::lock_guard<std::mutex> lock(g.mutex);
        g.stopping = true;
    }
    g.wake.notify_all();
    g.heartbeat.join();
}

int DataParallel::rank() const { return group_->launch.rank; }
int DataParallel::worldSize() const { return group_->launch.worldSize; }
const DistributedLaunch& DataParallel::launch() const { return group_->launch; }

void DataParallel::average(torch::Tensor& flat, const std::string& what) {
    std::vector<torch::Tensor> tensors = {flat};
    group_->collective(what, [&] { return group_->group->allreduce(tensors); });
    flat.div_(worldSize());
}

void DataParallel::broadcastFromRankZero(std::vector<torch::Tensor> tensors, const std::string& what) {
    for (torch::Tensor& t : tensors) {
        std::vector<torch::Tensor> one = {t};
        group_->collective(what, [&] { return group_->group->broadcast(one); });
    }
}

void DataParallel::barrier(const std::string& what) {
    group_->collective(what, [&] { return group_->group->barrier(); });
}

void DataParallel::announce(const std::string& key, const std::string& value) {
    group_->store->set(announcementKey(key, rank()), std::vector<uint8_t>(value.begin(), value.end()));
}

std::string DataParallel::awaitRank(int rank, const std::string& key, std::chrono::seconds limit) {
    Group& g = *group_;
    const std::string who = "rank " + std::to_string(rank);
    const auto start = std::chrono::steady_clock::now();
    int64_t lastBeat = -1;
    auto lastCheck = start;
    while (true) {
        try {
            if (g.store->check({announcementKey(key, rank)})) {
                const std::vector<uint8_t> value = g.store->get(announcementKey(key, rank));
                return {value.begin(), value.end()};
            }
            if (g.store->check({failedKey(rank)})) throw Error(who + " failed with an error of its own");
            const auto now = std::chrono::steady_clock::now();
            if (now - lastCheck >= 4 * kHeartbeatPeriod) {
                const int64_t beat = g.store->add(heartbeatKey(rank), 0);
                if (beat == lastBeat) throw Error(who + " stopped (killed, crashed or hung)");
                lastBeat = beat;
                lastCheck = now;
            }
            if (now - start > limit) throw Error(who + " did not finish within " + std::to_string(limit.count()) + " s");
        } catch (const Error& e) {
            throw Error("distributed training, rank " + std::to_string(g.launch.rank) + " of " + std::to_string(g.launch.worldSize) +
                        ": waiting for " + who + " to finish " + key + ": " + e.what());
        } catch (const std::exception& e) {
            g.fail("waiting for " + key, e);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

}  // namespace momask::train
