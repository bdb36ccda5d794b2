// The scalar reference evaluator called directly, as glshimLightVertices would with the SIMD kernels out of the way (spec notes §1-§3, §10).
#pragma once

namespace glshim::test::stress {

// glshimLightVertices' contract, evaluated by kernels::lightReference on the current context.
unsigned lightWithReference(int n, const float* positions, const float* normals, const float* colors, float* fp,
                            float* fs, float* bp, float* bs);

}  // namespace glshim::test::stress
