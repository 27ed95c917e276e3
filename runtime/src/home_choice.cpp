#include "foldvr/runtime/home_choice.h"

#include <limits>

#include "foldvr/runtime/errors.h"

namespace foldvr {

std::vector<std::uint32_t> chosenEntries(const HomeChoices& choices, const std::vector<float>& homeDistance) {
    std::vector<std::uint32_t> chosen(choices.groups());
    for (size_t g = 0; g < choices.groups(); ++g) {
        const std::uint32_t begin = choices.start[g], end = choices.start[g + 1];
        std::uint32_t best = begin;
        float bestKey = std::numeric_limits<float>::infinity();
        for (std::uint32_t i = begin; i < end; ++i) {
            const size_t home = size_t(choices.home[i]);
            FOLDVR_CHECK(home < homeDistance.size(), "home choice out of range");
            const float key = homeDistance[home] + choices.offMesh[i];
            if (key < bestKey) best = i, bestKey = key;
        }
        chosen[g] = best;
    }
    return chosen;
}

void chooseHomes(const HomeChoices& choices, const std::vector<float>& homeDistance, size_t triangles,
                 std::vector<std::uint32_t>& drawnBits) {
    drawnBits.assign((triangles + 31) / 32, ~std::uint32_t(0));
    const auto clear = [&](std::uint32_t t) {
        FOLDVR_CHECK(t < triangles, "home choice out of range");
        drawnBits[t / 32] &= ~(std::uint32_t(1) << (t % 32));
    };
    const std::vector<std::uint32_t> chosen = chosenEntries(choices, homeDistance);
    for (size_t g = 0; g < choices.groups(); ++g)
        for (std::uint32_t i = choices.start[g]; i < choices.start[g + 1]; ++i)
            if (i != chosen[g]) clear(choices.copy[i]);
}

void fixedHomes(const HomeChoices& choices, size_t triangles, std::vector<std::uint32_t>& drawnBits) {
    drawnBits.assign((triangles + 31) / 32, ~std::uint32_t(0));
    FOLDVR_CHECK(choices.fixed.empty() || choices.fixed.size() == choices.groups(), "home choice: fixed counts do not match");
    for (size_t g = 0; g < choices.groups(); ++g) {
        const std::uint32_t keep = choices.fixed.empty() ? 1u : choices.fixed[g];
        for (std::uint32_t i = choices.start[g] + keep; i < choices.start[g + 1]; ++i) {
            const std::uint32_t t = choices.copy[i];
            FOLDVR_CHECK(t < triangles, "home choice out of range");
            drawnBits[t / 32] &= ~(std::uint32_t(1) << (t % 32));
        }
    }
}

}  // namespace foldvr
