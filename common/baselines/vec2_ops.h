#pragma once
/// Small 2-D vector arithmetic on common::Vec2 for the planners (RVO2's
/// Vector2 operations: dot product, determinant, norms). Kept in its own
/// namespace so the operators do not leak into code that does not ask for them.

#include <cmath>

#include "common/sim/types.h"

namespace mact::common::vec2_ops {

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
inline Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
/// Dot product.
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// Determinant det([a b]) = a.x b.y - a.y b.x (> 0 when b is to the left of a).
inline double det(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double abs_sq(Vec2 a) { return dot(a, a); }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
/// a / |a|; precondition |a| > 0.
inline Vec2 normalize(Vec2 a) { return a / norm(a); }
/// a rotated by +90 degrees (to the left).
inline Vec2 left_perp(Vec2 a) { return {-a.y, a.x}; }
/// a rotated by -90 degrees (to the right).
inline Vec2 right_perp(Vec2 a) { return {a.y, -a.x}; }

}  // namespace mact::common::vec2_ops
