#pragma once
// A drawing of many shapes (the top view's mesh, the folding's masses and springs) kept as a texture while it does
// not change: each frame then costs llvmpipe one textured rectangle instead of thousands of small polygons, which
// is what keeps the window at 30 fps here (docs/editor.md "Performance"). The drawing is recorded into an ImGui draw
// list of its own and rendered by the ImGui backend into the texture whenever its key changes.
#include <cstdint>
#include <functional>

#include <imgui.h>

#include "foldvr/render/gl_handles.h"

namespace foldvr::gui {

class CanvasCache {
public:
    // Draws `paint` (shapes in screen coordinates, inside origin .. origin + size, which must be covered opaquely:
    // the texture is drawn as is) into `target` through the cache, painting again only when `key` changed.
    void draw(ImDrawList* target, ImVec2 origin, ImVec2 size, std::uint64_t key, const std::function<void(ImDrawList&)>& paint);

private:
    gl::Texture texture_;
    gl::Framebuffer framebuffer_;
    int width_ = 0, height_ = 0;
    std::uint64_t key_ = 0;
    bool valid_ = false;
};

// Keys: FNV-1a over the bytes of the values that decide a drawing.
class CanvasKey {
public:
    template <typename T>
    CanvasKey& add(const T& value) {
        return bytes(&value, sizeof value);
    }
    template <typename T>
    CanvasKey& addAll(const T* values, size_t count) {
        return bytes(values, sizeof(T) * count);
    }
    std::uint64_t value() const { return hash_; }

private:
    CanvasKey& bytes(const void* data, size_t size);
    std::uint64_t hash_ = 1469598103934665603ull;
};

}  // namespace foldvr::gui
