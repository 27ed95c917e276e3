#pragma once
// A CPU image shown in ImGui: an RGBA8 texture replaced whenever the image changes (its storage is immutable, so
// a new size makes a new texture). For the preview frames, the per-view layers and the layer overlays.
#include <imgui.h>

#include "foldvr/core/scene/image.h"
#include "foldvr/render/gl_handles.h"

namespace foldvr::gui {

class ImageTexture {
public:
    void set(const ImageRGBA8& image);
    void clear() { texture_.reset(); }
    explicit operator bool() const { return bool(texture_); }
    unsigned name() const { return texture_ ? texture_.get() : 0u; }
    ImTextureID id() const { return ImTextureID(std::uintptr_t(name())); }
    int width() const { return width_; }
    int height() const { return height_; }
    // ImGui::Image at `width` pixels wide, keeping the aspect ratio.
    void draw(float width) const;

private:
    gl::Texture texture_;
    int width_ = 0, height_ = 0;
};

}  // namespace foldvr::gui
