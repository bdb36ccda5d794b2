// A small worker pool for lighting large batches in parallel (issue 6: draws of ≥ 64k vertices).
#include "kernels/thread_pool.hpp"

#include <algorithm>
#include <new>
#include <system_error>

namespace glshim::kernels {

ThreadPool& ThreadPool::instance() {
    static ThreadPool pool;
    return pool;
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lk(m_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_)
        if (t.joinable()) t.join();
}

void ThreadPool::ensureWorkers(unsigned count) {
    while (workers_.size() < count) {
        const unsigned index = static_cast<unsigned>(workers_.size());
        workers_.emplace_back([this, index] { worker(index); });
    }
}

void ThreadPool::worker(unsigned index) {
    std::size_t seen = 0;
    for (;;) {
        std::pair<std::size_t, std::size_t> r;
        const std::function<void(std::size_t, std::size_t)>* job = nullptr;
        {
            std::unique_lock<std::mutex> lk(m_);
            wake_.wait(lk, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            if (index + 1 >= ranges_.size()) continue;  // not needed this round
            r = ranges_[index + 1];
            job = job_;
        }
        (*job)(r.first, r.second);
        {
            std::lock_guard<std::mutex> lk(m_);
            if (--pending_ == 0) done_.notify_one();
        }
    }
}

void ThreadPool::parallelFor(std::size_t n, unsigned parts, std::size_t align,
                             const std::function<void(std::size_t, std::size_t)>& fn) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock() || parts <= 1 || n == 0) {
        fn(0, n);
        return;
    }
    std::size_t chunk = (n + parts - 1) / parts;
    chunk = (chunk + align - 1) / align * align;
    // NOTE: with no memory or no thread to spare, the batch is lit on this thread alone (the
    // result is the same: the parts are independent).
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    bool parallel = false;
    try {
        for (std::size_t b = 0; b < n; b += chunk) ranges.emplace_back(b, std::min(n, b + chunk));
        const unsigned helpers = static_cast<unsigned>(ranges.size() - 1);
        std::lock_guard<std::mutex> lk(m_);
        try {
            ensureWorkers(helpers);
        } catch (const std::system_error&) {
        }
        if (workers_.size() >= helpers) {
            ranges_ = ranges;
            job_ = &fn;
            pending_ = helpers;
            ++generation_;
            parallel = true;
        }
    } catch (const std::bad_alloc&) {
    }
    if (!parallel) {
        fn(0, n);
        return;
    }
    wake_.notify_all();
    fn(ranges[0].first, ranges[0].second);
    std::unique_lock<std::mutex> lk(m_);
    done_.wait(lk, [&] { return pending_ == 0; });
}

}  // namespace glshim::kernels
