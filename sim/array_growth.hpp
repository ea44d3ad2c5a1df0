#pragma once
// How the step's largest arrays (the pair list, the PPE matrix) grow. std::vector's resize
// doubles the capacity when it runs out, and copies the old contents into the new block while
// both are held: one step with a few more pairs than the first made the pair list twice its size
// for the rest of the run (measured: the 25k-particle dam break column held 2.0M pairs of room
// for 1.0M pairs from its 5th step, 1.4 KB a particle of its 5.0 KB peak).
#include <cstddef>
#include <vector>

namespace isph {

/// Resizes v to n elements whose old values are not needed (the caller overwrites all of them).
/// Out of room, the old block is freed before the new one is taken, and the new one has 1/16
/// to spare, so that a slowly growing count reallocates rarely and wastes at most 6%.
template <class T>
void resize_for_overwrite(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity()) {
        std::vector<T>().swap(v);
        v.reserve(n + n / 16);
    }
    v.resize(n);
}

}  // namespace isph
