// The lit colors of display-list blocks kept for their next replay (geometry/lit_cache.hpp).
#include "geometry/lit_cache.hpp"

#include <algorithm>
#include <cstring>
#include <new>

namespace glshim::geometry {
namespace {

// What the standard containers allocate per element beside it: a map node's three links and
// colour, a list node's two links (a conservative estimate of libstdc++'s nodes).
constexpr std::size_t kMapNodeOverhead = 4 * sizeof(void*);
constexpr std::size_t kListNodeBytes = 3 * sizeof(void*);

}  // namespace

LitColorCache::Snapshot::Snapshot(const state::LightingGroup& g, std::size_t* c) : counter(c) {
    std::memcpy(bytes, &g, sizeof bytes);
    *counter += sizeof(Snapshot);
}

LitColorCache::Snapshot::~Snapshot() { *counter -= sizeof(Snapshot); }

bool LitColorCache::Snapshot::holds(const state::LightingGroup& g, std::uint64_t gen) const {
    if (gen != 0 && gen == generation) return true;  // the group has not changed since
    // Bytewise, so that a sign of zero or a NaN payload that changed is a change.
    if (std::memcmp(bytes, &g, sizeof bytes) != 0) return false;
    generation = gen;
    return true;
}

std::shared_ptr<const LitColorCache::Snapshot> LitColorCache::snapshotOf(const state::LightingGroup& g,
                                                                        std::uint64_t generation) {
    if (last_ && last_->holds(g, generation)) return last_;
    last_ = std::make_shared<const Snapshot>(g, &snapshotBytes_);
    last_->generation = generation;
    return last_;
}

bool LitColorCache::same(const Entry& e, const state::LightingGroup& lighting, std::uint64_t generation,
                         const LitInputs& in) const {
    // Bytewise, so that a sign of zero or a NaN payload that changed is a change.
    const LitInputs& k = e.inputs;
    return e.lighting->holds(lighting, generation) &&
           std::memcmp(&k.modelview, &in.modelview, sizeof k.modelview) == 0 &&
           std::memcmp(&k.normal, &in.normal, sizeof k.normal) == 0 &&
           std::memcmp(&k.color, &in.color, sizeof k.color) == 0 && k.normalize == in.normalize &&
           k.rescale == in.rescale && k.precision == in.precision && k.count == in.count;
}

const LitColorCache::Colors* LitColorCache::find(const Key& key, const state::LightingGroup& lighting,
                                                 std::uint64_t generation, const LitInputs& inputs) {
    const auto it = entries_.find(key);
    if (it == entries_.end() || !same(it->second, lighting, generation, inputs)) return nullptr;
    recency_.splice(recency_.begin(), recency_, it->second.recency);
    return &it->second.colors;
}

void LitColorCache::erase(Map::iterator it) {
    entryBytes_ -= it->second.bytes;
    recency_.erase(it->second.recency);
    entries_.erase(it);
}

const LitColorCache::Colors* LitColorCache::store(const Key& key, const state::LightingGroup& lighting,
                                                  std::uint64_t generation, const LitInputs& inputs,
                                                  const Colors& colors, std::size_t n) {
    if (const auto old = entries_.find(key); old != entries_.end()) erase(old);
    // The earlier column a column aliases (one-sided, the back colors are the front ones), or -1.
    int alias[4] = {-1, -1, -1, -1};
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < k && alias[k] < 0; ++j)
            if (!colors[static_cast<std::size_t>(k)].shared() &&
                colors[static_cast<std::size_t>(k)].col[0] == colors[static_cast<std::size_t>(j)].col[0])
                alias[k] = j;
    std::size_t floats = 0;
    for (int k = 0; k < 4; ++k) floats += (colors[static_cast<std::size_t>(k)].shared() || alias[k] >= 0) ? 0 : 4 * n;
    const std::size_t bytes = sizeof(Entry) + kMapNodeOverhead + kListNodeBytes + floats * sizeof(float);
    const bool newSnapshot = !last_ || !last_->holds(lighting, generation);
    const std::size_t need = bytes + (newSnapshot ? sizeof(Snapshot) : 0);
    if (need > kBudgetBytes) return nullptr;
    while (!recency_.empty() && this->bytes() + need > kBudgetBytes) erase(recency_.back());
    try {
        Entry e;
        e.lighting = snapshotOf(lighting, generation);
        e.inputs = inputs;
        e.data.resize(floats);
        std::size_t at = 0;
        for (std::size_t k = 0; k < 4; ++k) {
            const Columns<4>& src = colors[k];
            if (alias[k] >= 0) {
                e.colors[k] = e.colors[static_cast<std::size_t>(alias[k])];
                continue;
            }
            e.colors[k] = src;
            if (src.shared()) continue;
            for (std::size_t j = 0; j < 4; ++j) {
                std::copy_n(src.col[j], n, e.data.data() + at);
                e.colors[k].col[j] = e.data.data() + at;
                at += n;
            }
        }
        e.bytes = bytes;
        const auto it = entries_.emplace(key, std::move(e)).first;  // the old entry was erased above
        // The columns point into the data's buffer, which moved with it (a vector's move keeps it).
        try {
            recency_.push_front(it);
        } catch (const std::bad_alloc&) {
            entries_.erase(it);
            return nullptr;
        }
        it->second.recency = recency_.begin();
        entryBytes_ += bytes;
        return &it->second.colors;
    } catch (const std::bad_alloc&) {
        return nullptr;  // not kept: the batch is lit again next time
    }
}

void LitColorCache::forget(std::uint64_t tag) {
    auto it = entries_.lower_bound(Key{tag, 0});
    while (it != entries_.end() && it->first.first == tag) erase(it++);
}

void LitColorCache::clear() {
    entries_.clear();
    recency_.clear();
    entryBytes_ = 0;
    last_.reset();
}

}  // namespace glshim::geometry
