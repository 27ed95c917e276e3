// The cached canvas (canvas_cache.h).
#include "gui/canvas_cache.h"

#include <epoxy/gl.h>
#include <imgui_impl_opengl3.h>

#include <cmath>

namespace foldvr::gui {

CanvasKey& CanvasKey::bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
    return *this;
}

void CanvasCache::draw(ImDrawList* target, ImVec2 origin, ImVec2 size, std::uint64_t key,
                       const std::function<void(ImDrawList&)>& paint) {
    const int width = int(std::lround(size.x)), height = int(std::lround(size.y));
    if (width <= 0 || height <= 0) return;
    CanvasKey full;
    full.add(key).add(origin.x).add(origin.y);
    if (!texture_ || width != width_ || height != height_) {
        unsigned names[2] = {0, 0};
        glCreateTextures(GL_TEXTURE_2D, 1, &names[0]);
        texture_ = gl::Texture(names[0]);
        glTextureStorage2D(names[0], 1, GL_RGBA8, width, height);
        glTextureParameteri(names[0], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(names[0], GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glCreateFramebuffers(1, &names[1]);
        framebuffer_ = gl::Framebuffer(names[1]);
        glNamedFramebufferTexture(names[1], GL_COLOR_ATTACHMENT0, names[0], 0);
        width_ = width;
        height_ = height;
        valid_ = false;
    }
    if (!valid_ || full.value() != key_) {
        ImDrawList list(ImGui::GetDrawListSharedData());
        list._ResetForNewFrame();
        // The flags ImGui gives its windows' lists each frame (from the style).
        const ImGuiStyle& style = ImGui::GetStyle();
        list.Flags = ImDrawListFlags_None;
        if (style.AntiAliasedLines) list.Flags |= ImDrawListFlags_AntiAliasedLines;
        if (style.AntiAliasedLinesUseTex && !(ImGui::GetIO().Fonts->Flags & ImFontAtlasFlags_NoBakedLines))
            list.Flags |= ImDrawListFlags_AntiAliasedLinesUseTex;
        if (style.AntiAliasedFill) list.Flags |= ImDrawListFlags_AntiAliasedFill;
        if (ImGui::GetIO().BackendFlags & ImGuiBackendFlags_RendererHasVtxOffset) list.Flags |= ImDrawListFlags_AllowVtxOffset;
        list.PushTextureID(ImGui::GetIO().Fonts->TexID);
        list.PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y));
        paint(list);
        ImDrawList* lists[] = {&list};
        ImDrawData data;
        data.Valid = true;
        data.CmdLists = lists;
        data.CmdListsCount = 1;
        data.TotalVtxCount = list.VtxBuffer.Size;
        data.TotalIdxCount = list.IdxBuffer.Size;
        data.DisplayPos = origin;
        data.DisplaySize = ImVec2(float(width), float(height));
        data.FramebufferScale = ImVec2(1.0f, 1.0f);
        GLint previous = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
        const float clear[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv(framebuffer_.get(), GL_COLOR, 0, clear);
        ImGui_ImplOpenGL3_RenderDrawData(&data);  // saves and restores the GL state it changes
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
        key_ = full.value();
        valid_ = true;
    }
    // The backend draws with y down from DisplayPos at the top; GL stores row 0 at the bottom: flip v.
    target->AddImage(ImTextureID(std::uintptr_t(texture_.get())), origin, ImVec2(origin.x + float(width), origin.y + float(height)),
                     ImVec2(0, 1), ImVec2(1, 0));
}

}  // namespace foldvr::gui
