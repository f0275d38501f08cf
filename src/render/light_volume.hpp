#pragma once
// The mesh drawn once per point light (instanced) to bound the pixels it can light: an icosphere that encloses the
// unit sphere.
#include "gl/buffer.hpp"
#include "gl/vertex_array.hpp"

namespace lucerna {

class LightVolumeMesh {
public:
    LightVolumeMesh();
    void draw_instances(int count) const;
    // Scale from the unit sphere's radius to the icosphere's vertex radius so its faces lie outside the sphere.
    float enclosing_scale() const { return enclosing_scale_; }

private:
    gl::Buffer vertices_;
    gl::Buffer indices_;
    gl::VertexArray vao_;
    int index_count_ = 0;
    float enclosing_scale_ = 1.0f;
};

}  // namespace lucerna
