#pragma once
// RAII owners of GL object names. They must be destroyed on the thread whose context created them, with that
// context current (the renderer's objects live and die with the renderer, on the GL thread).
#include <utility>

namespace foldvr::gl {

using Deleter = void (*)(unsigned name);

template <Deleter destroy> class Handle {
public:
    Handle() = default;
    explicit Handle(unsigned name) : name_(name) {}
    Handle(Handle&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            name_ = std::exchange(o.name_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }
    void reset() {
        if (name_) destroy(name_);
        name_ = 0;
    }
    unsigned get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }

private:
    unsigned name_ = 0;
};

void deleteBuffer(unsigned name);
void deleteTexture(unsigned name);
void deleteVertexArray(unsigned name);
void deleteFramebuffer(unsigned name);
void deleteRenderbuffer(unsigned name);
void deleteProgram(unsigned name);

using Buffer = Handle<deleteBuffer>;
using Texture = Handle<deleteTexture>;
using VertexArray = Handle<deleteVertexArray>;
using Framebuffer = Handle<deleteFramebuffer>;
using Renderbuffer = Handle<deleteRenderbuffer>;
using Program = Handle<deleteProgram>;

}  // namespace foldvr::gl
