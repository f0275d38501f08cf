// Skins and morph targets (docs/animation.md): one invocation per vertex writes the object's own vertex buffer
// from the rest vertex, the morph targets' deltas times their weights, then the skin matrix (the weighted sum of
// the vertex's joint matrices). Normals go through the weighted sum of the joints' normal matrices (each joint's
// inverse transpose, made on the CPU: the Khronos Sample Viewer's rule), tangents through the skin matrix.
// src/assets/mesh_deformation.cpp is the same sum on the CPU.
#include "common/bindings.h"

layout(local_size_x = DEFORM_GROUP_SIZE) in;
layout(std430, binding = BINDING_DEFORM_REST) readonly buffer Rest { float rest[]; };
layout(std430, binding = BINDING_DEFORM_OUT) writeonly buffer Deformed { float deformed[]; };
layout(std430, binding = BINDING_DEFORM_INFLUENCES) readonly buffer Influences { uint influences[]; };
layout(std430, binding = BINDING_DEFORM_DELTAS) readonly buffer Deltas { float deltas[]; };
layout(std430, binding = BINDING_DEFORM_POSE) readonly buffer Pose { float pose[]; };

uniform uint u_vertex_count;
uniform uint u_influences;       // joint slots per vertex (0: no skin)
uniform uint u_joint_count;      // joints (DEFORM_JOINT_FLOATS each) at the start of Pose
uniform uint u_targets;          // morph targets (weights follow the matrices in Pose)
uniform uint u_delta_attributes; // DEFORM_NORMAL_DELTAS | DEFORM_TANGENT_DELTAS

vec3 rest3(uint v, uint offset) {
    uint i = v * 12u + offset;
    return vec3(rest[i], rest[i + 1u], rest[i + 2u]);
}

vec3 delta(uint target, uint slot, uint slots, uint v) {
    uint i = ((target * slots + slot) * u_vertex_count + v) * 3u;
    return vec3(deltas[i], deltas[i + 1u], deltas[i + 2u]);
}

mat4 joint_matrix(uint j) {
    if (j >= u_joint_count) return mat4(1.0);
    uint i = j * uint(DEFORM_JOINT_FLOATS);
    return mat4(pose[i], pose[i + 1u], pose[i + 2u], pose[i + 3u], pose[i + 4u], pose[i + 5u], pose[i + 6u],
                pose[i + 7u], pose[i + 8u], pose[i + 9u], pose[i + 10u], pose[i + 11u], pose[i + 12u],
                pose[i + 13u], pose[i + 14u], pose[i + 15u]);
}

mat3 joint_normal_matrix(uint j) {
    if (j >= u_joint_count) return mat3(1.0);
    uint i = j * uint(DEFORM_JOINT_FLOATS) + 16u;
    return mat3(pose[i], pose[i + 1u], pose[i + 2u], pose[i + 3u], pose[i + 4u], pose[i + 5u], pose[i + 6u],
                pose[i + 7u], pose[i + 8u]);
}

vec3 normalize_or(vec3 v, vec3 fallback) {
    float len = length(v);
    return len > 0.0 ? v / len : fallback;
}

void main() {
    uint v = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * uint(DEFORM_GROUP_SIZE) + gl_GlobalInvocationID.x;
    if (v >= u_vertex_count) return;
    vec3 position = rest3(v, 0u), rest_normal = rest3(v, 3u);
    vec4 rest_tangent = vec4(rest3(v, 8u), rest[v * 12u + 11u]);
    vec3 normal = rest_normal, tangent = rest_tangent.xyz;

    uint attributes = 1u + ((u_delta_attributes & DEFORM_NORMAL_DELTAS) != 0u ? 1u : 0u) +
                      ((u_delta_attributes & DEFORM_TANGENT_DELTAS) != 0u ? 1u : 0u);
    for (uint t = 0u; t < u_targets; ++t) {
        float w = pose[u_joint_count * uint(DEFORM_JOINT_FLOATS) + t];
        if (w == 0.0) continue;
        uint a = 0u;
        position += w * delta(t, a++, attributes, v);
        if ((u_delta_attributes & DEFORM_NORMAL_DELTAS) != 0u) normal += w * delta(t, a++, attributes, v);
        if ((u_delta_attributes & DEFORM_TANGENT_DELTAS) != 0u) tangent += w * delta(t, a++, attributes, v);
    }

    if (u_influences > 0u) {
        mat4 m = mat4(0.0);
        mat3 n = mat3(0.0);
        float total = 0.0;
        for (uint k = 0u; k < u_influences; ++k) {
            uint i = (v * u_influences + k) * 2u;
            float w = uintBitsToFloat(influences[i + 1u]);
            if (w == 0.0) continue;
            m += w * joint_matrix(influences[i]);
            n += w * joint_normal_matrix(influences[i]);
            total += w;
        }
        if (total > 0.0) {
            position = (m * vec4(position, 1.0)).xyz;
            normal = n * normal;
            tangent = mat3(m) * tangent;
        }
    }
    normal = normalize_or(normal, rest_normal);
    tangent = normalize_or(tangent, rest_tangent.xyz);

    uint o = v * 12u;
    deformed[o + 0u] = position.x;
    deformed[o + 1u] = position.y;
    deformed[o + 2u] = position.z;
    deformed[o + 3u] = normal.x;
    deformed[o + 4u] = normal.y;
    deformed[o + 5u] = normal.z;
    deformed[o + 6u] = rest[o + 6u];
    deformed[o + 7u] = rest[o + 7u];
    deformed[o + 8u] = tangent.x;
    deformed[o + 9u] = tangent.y;
    deformed[o + 10u] = tangent.z;
    deformed[o + 11u] = rest_tangent.w;
}
