// A small worker pool for lighting large batches in parallel (issue 6: draws of ≥ 64k vertices).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace glshim::kernels {

class ThreadPool {
public:
    static ThreadPool& instance();
    ~ThreadPool();

    // Runs fn on `parts` contiguous ranges of [0, n), split on multiples of `align`; the calling
    // thread takes the first range. If the pool is busy (another thread's draw), runs inline.
    void parallelFor(std::size_t n, unsigned parts, std::size_t align,
                     const std::function<void(std::size_t, std::size_t)>& fn);

private:
    ThreadPool() = default;
    void ensureWorkers(unsigned count);
    void worker(unsigned index);

    std::mutex busy_;  // one parallelFor at a time
    std::mutex m_;
    std::condition_variable wake_, done_;
    std::vector<std::thread> workers_;
    const std::function<void(std::size_t, std::size_t)>* job_ = nullptr;
    std::vector<std::pair<std::size_t, std::size_t>> ranges_;
    std::size_t generation_ = 0;
    unsigned pending_ = 0;
    bool stop_ = false;
};

}  // namespace glshim::kernels
