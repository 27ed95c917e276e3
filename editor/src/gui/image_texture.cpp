// CPU images as ImGui textures (image_texture.h).
#include "gui/image_texture.h"

#include <epoxy/gl.h>

namespace foldvr::gui {

void ImageTexture::set(const ImageRGBA8& image) {
    if (image.width <= 0 || image.height <= 0) {
        clear();
        return;
    }
    if (!texture_ || image.width != width_ || image.height != height_) {
        unsigned name = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        texture_ = gl::Texture(name);
        glTextureStorage2D(name, 1, GL_RGBA8, image.width, image.height);
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        width_ = image.width;
        height_ = image.height;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture_.get(), 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.at(0, 0));
}

void ImageTexture::draw(float width) const {
    if (!texture_) return;
    ImGui::Image(id(), ImVec2(width, width * float(height_) / float(width_)));
}

}  // namespace foldvr::gui
