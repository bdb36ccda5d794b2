// The derivation cache: derived lighting and its key, kept while the lighting inputs are unchanged (GL 2.1 §2.14.1).
#pragma once

#include <cstdint>

#include "validate/derived_lighting.hpp"
#include "validate/lighting_inputs.hpp"

namespace glshim::validate {

enum class Precision { Exact, Fast };

class LightingCache {
public:
    // Derives the kernel inputs, or reuses them when the inputs' generations, the normal enables,
    // the precision, whether the batch has colors and (where color material reads it) the current
    // color are those of the last derivation. False: the state needs the scalar reference.
    bool prepare(const LightingInputs& in, bool hasColor, Precision p);
    // How many times prepare derived (the rest it reused).
    std::uint64_t derivations() const { return derivations_; }
    bool valid() const { return valid_; }
    std::uint64_t keyHash() const { return keyHash_; }
    const LightingKey& key() const { return exact_.key; }
    const DerivedLighting& derived() const { return exact_; }
    // The float copy, meaningful when the kernels run in float lanes (fast, or floatLanes()).
    const DerivedLightingT<float>& derivedFloat() const { return fast_; }
    Precision effectivePrecision() const { return effective_; }
    // Exact mode in float lanes (twice the lanes of double): keys whose worst error float
    // arithmetic keeps within the exact bound (lighting_cache.cpp says which).
    bool floatLanes() const { return floatLanes_; }
    // The inputs the cached values were derived from (their lighting group is the cache's copy).
    LightingInputs inputs() const;

private:
    bool valid_ = false;
    bool cached_ = false;
    Precision precision_ = Precision::Exact;   // asked for
    Precision effective_ = Precision::Exact;   // used (fast falls back to exact for some keys)
    bool hasColor_ = false;
    std::uint64_t lightingGeneration_ = 0, modelviewGeneration_ = 0;
    std::uint64_t derivations_ = 0;
    state::LightingGroup lighting_{};  // the copy inputs() points to
    bool normalize_ = false, rescale_ = false;
    glm::mat4 modelview_{1.0f};
    glm::vec4 currentColor_{1.0f};
    DerivedLighting exact_{};
    DerivedLightingT<float> fast_{};
    bool floatLanes_ = false;
    std::uint64_t keyHash_ = 0;
};

}  // namespace glshim::validate
