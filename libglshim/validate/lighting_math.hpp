// The small pieces of the lighting equation both validate and the reference evaluator use (GL 2.1 §2.11.3, §2.14.1; spec notes §10).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace glshim::validate {

// unit(x), with the zero vector (and anything non-finite in length) kept as it is.
inline glm::dvec3 unit(const glm::dvec3& v) {
    // NOTE: scale by the largest component first so |v|² cannot overflow or underflow.
    const double m = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    if (!(m > 0.0) || !std::isfinite(m)) return m == 0.0 ? glm::dvec3(0.0) : v;
    const glm::dvec3 s = v / m;
    return s / std::sqrt(glm::dot(s, s));
}

// x^e for x ≥ 0 with 0^0 = 1 (GL 2.1 §2.1.1).
inline double powSpec(double x, double e) { return e == 0.0 ? 1.0 : std::pow(x, e); }

// cos(cutoff) in double, exact at 90 and 0 (spec notes §10).
inline double cosCutoff(double degrees) {
    if (degrees == 90.0) return 0.0;
    if (degrees == 0.0) return 1.0;
    return std::cos(degrees * (3.14159265358979323846 / 180.0));
}

// How normals reach eye space (GL 2.1 §2.11.3): n_eye[r] = dot(n_obj, inverse[r].xyz) · rescale.
struct NormalTransform {
    glm::dmat4 inverse{1.0};  // M⁻¹; the identity when M is singular or its inverse not finite (spec notes §10)
    double rescale = 1.0;     // GL_RESCALE_NORMAL's factor from the third row of M⁻¹, else 1
};
inline NormalTransform normalTransform(const glm::dmat4& M, bool rescaleNormalEnabled) {
    NormalTransform t;
    const double det = glm::determinant(M);
    if (det != 0.0 && std::isfinite(det)) {
        t.inverse = glm::inverse(M);
        bool finite = true;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) finite = finite && std::isfinite(t.inverse[c][r]);
        if (!finite) t.inverse = glm::dmat4(1.0);
    }
    if (rescaleNormalEnabled) {
        // column-major inverse[col][row]: the third row is inverse[0..2][2]
        const glm::dmat4& inv = t.inverse;
        const double s = inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2];
        if (s > 0.0 && std::isfinite(s)) t.rescale = 1.0 / std::sqrt(s);
    }
    return t;
}

}  // namespace glshim::validate
