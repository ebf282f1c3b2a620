#pragma once
// Data-parallel training over libtorch's c10d: a ProcessGroupGloo (CPU collectives over TCP) whose
// ranks meet at a c10d::TCPStore hosted by rank 0. The c10d and Gloo headers stay in
// DataParallel.cpp; this header only needs <torch/torch.h> for the tensor type.
//
// Launch contract (the same as torchrun's): the environment of every rank holds
//   RANK         this process's rank, 0 .. WORLD_SIZE-1
//   WORLD_SIZE   number of ranks
//   LOCAL_RANK   rank on this machine (read and checked; a CPU rank does not use it)
//   MASTER_ADDR  host of rank 0, where the TCPStore listens
//   MASTER_PORT  its TCP port
// plus, optionally, MOMASK_DIST_TIMEOUT_SECONDS: how long a collective (an all-reduce, a broadcast,
// a barrier) waits for the other ranks before it fails (default 60 s). With neither RANK nor
// WORLD_SIZE set, or WORLD_SIZE=1, training runs in one process as without this class.
//
// Lost ranks: every rank bumps a heartbeat counter in the store twice a second from a thread of its
// own. When a collective fails (a peer's connection closed, or the timeout passed), the rank reads
// the counters twice, 1.5 s apart, and throws momask::Error naming the ranks whose heartbeat stopped
// ("rank 1 stopped (killed, crashed or hung)"); when the store itself cannot be reached, rank 0 is
// the one lost (it hosts the store). A rank that leaves by an exception marks itself as failed in
// the store, which the others' message names too.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace momask::train {

struct DistributedLaunch {
    int rank = 0, worldSize = 1, localRank = 0;
    std::string masterAddress;
    int masterPort = 0;
    std::chrono::milliseconds timeout{60000};   // of every collective

    // The launch described by the environment (above), or nullopt for a one-process run. Throws
    // momask::Error naming the variable for a missing or malformed value ("RANK=2: must be below
    // WORLD_SIZE=2").
    static std::optional<DistributedLaunch> fromEnvironment();
};

class DataParallel {
public:
    // Joins the group: blocks until all worldSize ranks have reached the store (up to the timeout).
    explicit DataParallel(const DistributedLaunch& launch);
    ~DataParallel();
    DataParallel(const DataParallel&) = delete;
    DataParallel& operator=(const DataParallel&) = delete;

    int rank() const;
    int worldSize() const;
    const DistributedLaunch& launch() const;

    // Replaces every tensor's values, in place, by the average over the ranks (float32 or float64
    // tensors; one flat tensor per call is the fast way). `what` names the step in errors.
    void average(torch::Tensor& flat, const std::string& what);
    // Replaces every tensor's values, in place, by rank 0's.
    void broadcastFromRankZero(std::vector<torch::Tensor> tensors, const std::string& what);
    // Returns when every rank has called it (up to the timeout).
    void barrier(const std::string& what);
    // For slow work before the first collective (preparing data in a shared folder): this rank
    // announces it is done with `key`, with a `value` for the others to read (e.g. the folder it
    // prepared); awaitRank returns that value once rank `rank` has announced `key`, waiting up to
    // `limit` (not the collective timeout) while that rank's heartbeat is alive.
    void announce(const std::string& key, const std::string& value = "done");
    std::string awaitRank(int rank, const std::string& key, std::chrono::seconds limit);

private:
    struct Group;
    std::unique_ptr<Group> group_;
};

}  // namespace momask::train
