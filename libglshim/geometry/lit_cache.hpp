// The lit colors of display-list blocks, kept for replays with unchanged lighting inputs
// (Pipeline::beginReuse). Bounded in all it holds, least recently used first out.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "geometry/vertex.hpp"
#include "kernels/simd.hpp"
#include "state/lighting_state.hpp"

namespace glshim::geometry {

// What one lighting batch of a block was lit from. The lighting group is compared through its
// object representation (bytes read, never written back): a sign of zero or a NaN payload that
// changed is a change, and padding that differs after a glPopAttrib only costs one relighting.
struct LitInputs {
    glm::mat4 modelview{1.0f};
    glm::vec3 normal{0.0f};  // the current normal the block inherits (0 when it sets its own)
    glm::vec4 color{0.0f};   // the current color, under color material (0 otherwise)
    bool normalize = false, rescale = false;
    kernels::Precision precision = kernels::Precision::Exact;
    std::size_t count = 0;  // vertices in the batch
};

class LitColorCache {
public:
    // NOTE: the bound covers everything the cache holds: the colors, each entry with its map and
    // recency nodes, and the snapshots of the lighting group the entries were lit under.
    static constexpr std::size_t kBudgetBytes = std::size_t{64} << 20;
    using Key = std::pair<std::uint64_t, std::uint32_t>;  // block tag, batch index in the block
    using Colors = std::array<Columns<4>, 4>;  // front primary, front secondary, back primary, back secondary

    LitColorCache() = default;
    LitColorCache(const LitColorCache&) = delete;
    LitColorCache& operator=(const LitColorCache&) = delete;

    // The colors kept for `key` when they were lit from `lighting` and `inputs` (the entry becomes
    // the most recently used), or null. `generation` is the lighting group's
    // (state::Context::lightingGeneration): an entry lit at the same generation needs no compare
    // of the group; another is compared bit for bit (the group may have come back to its value).
    const Colors* find(const Key& key, const state::LightingGroup& lighting, std::uint64_t generation,
                       const LitInputs& inputs);
    // Keeps a copy of `colors` (n vertices; a column that aliases an earlier one stays an alias)
    // for `key`, evicting the least recently used entries to stay within the budget. Returns the
    // kept copy, or null when it cannot keep one (larger than the budget, or out of memory).
    const Colors* store(const Key& key, const state::LightingGroup& lighting, std::uint64_t generation,
                        const LitInputs& inputs, const Colors& colors, std::size_t n);
    // Drops every batch of block `tag` (a deleted or redefined list's blocks).
    void forget(std::uint64_t tag);
    void clear();

    std::size_t bytes() const { return entryBytes_ + snapshotBytes_; }
    std::size_t entries() const { return entries_.size(); }

private:
    struct Snapshot {
        explicit Snapshot(const state::LightingGroup& g, std::size_t* counter);
        ~Snapshot();
        Snapshot(const Snapshot&) = delete;
        Snapshot& operator=(const Snapshot&) = delete;
        unsigned char bytes[sizeof(state::LightingGroup)];
        std::size_t* counter;
        // The latest generation of the group known to hold these bytes (0: none).
        mutable std::uint64_t generation = 0;
        bool holds(const state::LightingGroup& g, std::uint64_t gen) const;
    };
    struct Entry;
    using Map = std::map<Key, Entry>;
    struct Entry {
        std::shared_ptr<const Snapshot> lighting;  // shared by the entries lit under one state
        LitInputs inputs;
        std::vector<float> data;  // the non-shared color columns
        Colors colors;
        std::list<Map::iterator>::iterator recency;
        std::size_t bytes = 0;  // what this entry costs the budget
    };
    bool same(const Entry& e, const state::LightingGroup& lighting, std::uint64_t generation,
              const LitInputs& inputs) const;
    std::shared_ptr<const Snapshot> snapshotOf(const state::LightingGroup& g, std::uint64_t generation);
    void erase(Map::iterator it);

    // Declared first: the snapshots count themselves out here when the entries below release them.
    std::size_t snapshotBytes_ = 0;
    std::size_t entryBytes_ = 0;
    std::shared_ptr<const Snapshot> last_;  // the newest snapshot, shared while the state stays
    Map entries_;
    std::list<Map::iterator> recency_;  // most recently used first
};

}  // namespace glshim::geometry
