#pragma once
#include "gl/handle.hpp"

namespace lucerna::gl {

// One GL query object (GL_TIME_ELAPSED, GL_SAMPLES_PASSED, ...).
class Query {
public:
    Query() = default;
    explicit Query(GLenum target) : target_(target) {
        GLuint id = 0;
        glCreateQueries(target, 1, &id);
        handle_ = Handle<detail::delete_query>(id);
    }
    void begin() { glBeginQuery(target_, handle_.id()); }
    void end() { glEndQuery(target_); }
    bool available() const {
        GLint ready = 0;
        glGetQueryObjectiv(handle_.id(), GL_QUERY_RESULT_AVAILABLE, &ready);
        return ready != 0;
    }
    // Blocks until the result is there.
    GLuint64 result() const {
        GLuint64 value = 0;
        glGetQueryObjectui64v(handle_.id(), GL_QUERY_RESULT, &value);
        return value;
    }
    GLuint id() const { return handle_.id(); }

private:
    Handle<detail::delete_query> handle_;
    GLenum target_ = GL_TIME_ELAPSED;
};

}  // namespace lucerna::gl
