// Atlas step 4: the chart-respecting 5x5 Gaussian (docs/pipeline.md "Step 1", Filter; atlas.h).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "foldvr/core/scene/atlas.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr int kRadius = 2;  // texels: the 5x5 window of docs/pipeline.md "Step 1"
// Rows per work item: large enough that the atomic counter is cheap, small enough to balance empty page areas.
constexpr int kRowsPerTask = 16;
// Below this many texels a second thread costs more than it saves.
constexpr size_t kTexelsPerThread = 1 << 16;

}  // namespace

void blurWithinCharts(const Atlas& atlas, std::vector<float>& layer, double sigmaTexels) {
    if (!(sigmaTexels > 0.0 && sigmaTexels <= 100.0))
        throw InputError("", "atlas blur: sigma must be in (0, 100] texels");
    const size_t side = size_t(atlas.pageSize);
    const size_t texels = size_t(atlas.pageCount) * side * side;
    FOLDVR_CHECK(layer.size() == texels && atlas.texelChart.size() == texels, "atlas layer size");
    if (texels == 0) return;

    float weight[2 * kRadius + 1][2 * kRadius + 1];
    for (int dy = -kRadius; dy <= kRadius; ++dy)
        for (int dx = -kRadius; dx <= kRadius; ++dx)
            weight[dy + kRadius][dx + kRadius] = float(std::exp(-(dx * dx + dy * dy) / (2.0 * sigmaTexels * sigmaTexels)));

    const std::vector<float> source = layer;
    const int rows = atlas.pageCount * atlas.pageSize;  // pages stacked: row r is row r % side of page r / side
    std::atomic<int> nextRow{0};
    auto work = [&]() {
        for (int first; (first = nextRow.fetch_add(kRowsPerTask)) < rows;) {
            for (int r = first; r < std::min(rows, first + kRowsPerTask); ++r) {
                const int page = r / atlas.pageSize, y = r % atlas.pageSize;
                const size_t pageBase = size_t(page) * side * side;
                for (int x = 0; x < atlas.pageSize; ++x) {
                    const size_t i = pageBase + size_t(y) * side + size_t(x);
                    const std::int32_t chart = atlas.texelChart[i];
                    if (chart < 0) continue;
                    float sum = 0.0f, total = 0.0f;
                    for (int dy = -kRadius; dy <= kRadius; ++dy) {
                        const int yy = y + dy;
                        if (yy < 0 || yy >= atlas.pageSize) continue;  // windows stop at the page border
                        for (int dx = -kRadius; dx <= kRadius; ++dx) {
                            const int xx = x + dx;
                            if (xx < 0 || xx >= atlas.pageSize) continue;
                            const size_t j = pageBase + size_t(yy) * side + size_t(xx);
                            if (atlas.texelChart[j] != chart) continue;
                            const float w = weight[dy + kRadius][dx + kRadius];
                            sum += w * source[j];
                            total += w;
                        }
                    }
                    layer[i] = sum / total;  // total > 0: the centre texel is always in its own chart
                }
            }
        }
    };
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threads = unsigned(std::min<size_t>(hardware, std::max<size_t>(1, atlas.usedTexels / kTexelsPerThread)));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

}  // namespace foldvr
