#include "gl_renderer_3d.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "camera.hpp"
#include "gl_program.hpp"

namespace isph::render {
namespace {

// ---- shaders ------------------------------------------------------------------------------------
// GLSL 3.30 (flat varyings, gl_FragDepth, texelFetch); llvmpipe's compatibility context has it.
// Lighting: a key light from above and to the left of the camera, which sets the faces of a
// body apart, and a headlight fill, so that what faces the camera keeps about 90% of its
// colour (the colour map stays readable); ambient + Lambert diffuse + a small Blinn-Phong
// highlight of the key light.

constexpr const char* kShade = R"(
uniform vec3 u_light;  // towards the key light, unit
vec3 shade(vec3 base, vec3 n, vec3 v) {
    float key = max(dot(n, u_light), 0.0), fill = max(dot(n, v), 0.0);
    float spec = pow(max(dot(n, normalize(u_light + v)), 0.0), 48.0);
    return min(base * (0.3 + 0.45 * key + 0.35 * fill) + vec3(0.18 * spec), vec3(1.0));
}
)";

// sphere impostor: a quad facing the eye through the centre, big enough to hold the sphere's
// silhouette; each fragment intersects its eye ray with the sphere (discarding misses), is lit
// with the true normal and writes the hit point's depth, so spheres cut each other correctly.
// Positions are relative to the centre: the ray maths stays accurate for small spheres far away.
constexpr const char* kSphereVs = R"(
layout(location = 0) in vec3 a_local;   // quad corner - centre [m]
layout(location = 1) in vec3 a_centre;  // [m]
layout(location = 2) in float a_radius; // [m]
layout(location = 3) in vec4 a_color;
uniform mat4 u_clip_from_world;
uniform vec3 u_eye;
out vec3 v_local;
flat out vec3 v_eye;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec4 v_color;
void main() {
    gl_Position = u_clip_from_world * vec4(a_centre + a_local, 1.0);
    v_local = a_local;
    v_eye = u_eye - a_centre;
    v_centre = a_centre;
    v_radius = a_radius;
    v_color = a_color;
}
)";

constexpr const char* kSphereFs = R"(
in vec3 v_local;
flat in vec3 v_eye;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec4 v_color;
uniform mat4 u_clip_from_world;
out vec4 frag;
void main() {
    vec3 d = v_local - v_eye;                          // along the eye ray
    vec3 c = v_local - (dot(v_local, d) / dot(d, d)) * d;  // the ray's point closest to the centre
    float r2 = v_radius * v_radius, c2 = dot(c, c);
    if (c2 > r2) discard;
    vec3 dir = normalize(d);
    vec3 hit = c - sqrt(r2 - c2) * dir;                // the near intersection
    vec4 clip = u_clip_from_world * vec4(v_centre, 1.0) + u_clip_from_world * vec4(hit, 0.0);
    gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
    frag = vec4(shade(v_color.rgb, hit / v_radius, -dir), 1.0);
}
)";

// meshes: smooth-shaded front faces. With a clip plane the cut-away half is discarded, and
// the cut face ("cap") is drawn by the classic stencil method: the kept surface is rasterised
// with the stencil inverted per fragment, so that the pixels whose eye ray crosses it an odd
// number of times (the ray enters the solid through the cut) are set; a quad on the plane is
// then drawn there, depth-tested at the plane's true depth, lit as the plane (u_cap).
constexpr const char* kMeshVs = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_clip_from_world;
out vec3 v_world;
out vec3 v_normal;
void main() {
    gl_Position = u_clip_from_world * vec4(a_pos, 1.0);
    v_world = a_pos;
    v_normal = a_normal;
}
)";

constexpr const char* kMeshFs = R"(
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec4 u_color;
uniform int u_clip_on;
uniform int u_cap;
uniform vec3 u_clip_point;
uniform vec3 u_clip_normal;  // unit
out vec4 frag;
void main() {
    vec3 v = normalize(u_eye - v_world);
    if (u_cap != 0) {
        vec3 n = dot(u_clip_normal, v) > 0.0 ? u_clip_normal : -u_clip_normal;
        frag = vec4(shade(u_color.rgb, n, v), 1.0);
        return;
    }
    if (u_clip_on != 0 && dot(v_world - u_clip_point, u_clip_normal) > 0.0) discard;
    vec3 n = normalize(v_normal);
    frag = vec4(shade(u_color.rgb, gl_FrontFacing ? n : -n, v), 1.0);
}
)";

// segments: quads built in clip space (constant width on screen, depth-tested), discs at the
// ends for round caps and joins
constexpr const char* kLineVs = R"(
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec2 a_local;   // [px]
layout(location = 2) in float a_radius; // [px]
layout(location = 3) in vec4 a_color;
out vec2 v_local;
flat out float v_radius;
flat out vec4 v_color;
void main() {
    gl_Position = a_clip;
    v_local = a_local;
    v_radius = a_radius;
    v_color = a_color;
}
)";

constexpr const char* kLineFs = R"(
in vec2 v_local;
flat in float v_radius;
flat in vec4 v_color;
out vec4 frag;
void main() {
    if (length(v_local) > v_radius) discard;
    frag = vec4(v_color.rgb, 1.0);
}
)";

// resolve: each output pixel is the mean of its factor x factor block of the supersampled view
constexpr const char* kResolveVs = R"(
layout(location = 0) in vec2 a_pos;
void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }
)";

constexpr const char* kResolveFs = R"(
uniform sampler2D u_image;
uniform ivec2 u_origin;  // window pixel of the view's lower-left corner
uniform int u_factor;
out vec4 frag;
void main() {
    ivec2 base = (ivec2(gl_FragCoord.xy) - u_origin) * u_factor;
    vec4 sum = vec4(0.0);
    for (int j = 0; j < u_factor; ++j)
        for (int i = 0; i < u_factor; ++i) sum += texelFetch(u_image, base + ivec2(i, j), 0);
    frag = sum / float(u_factor * u_factor);
}
)";

// the cut face of a body is drawn in its colour times this: a darker section
constexpr float kCapShade = 0.62f;

GLint loc(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

void set_common(GLuint program, const ViewTransform& v, const Vec3f& light) {
    glUseProgram(program);
    glUniformMatrix4fv(loc(program, "u_clip_from_world"), 1, GL_FALSE, v.clip_from_world.data());
    if (const GLint l = loc(program, "u_eye"); l >= 0) glUniform3fv(l, 1, v.eye.data());
    if (const GLint l = loc(program, "u_light"); l >= 0) glUniform3fv(l, 1, light.data());
}

struct SphereVertex {
    float lx, ly, lz;  // corner - centre [m]
    float cx, cy, cz;  // centre [m]
    float r;           // [m]
    Rgba c;
};

struct LineVertex {
    float x, y, z, w;  // clip space
    float lx, ly;      // [px]
    float r;           // [px]
    Rgba c;
};

template <class V>
void attrib(GLuint index, int n, GLenum type, const std::vector<V>& v, std::size_t offset) {
    glVertexAttribPointer(index, n, type, type == GL_UNSIGNED_BYTE ? GL_TRUE : GL_FALSE, sizeof(V),
                          reinterpret_cast<const char*>(v.data()) + offset);
}

// near and far planes around everything in front of the camera, with room to spare
std::array<float, 2> depth_range(const Frame& f, const Camera& cam) {
    const Vec3f view = cam.target - cam.eye;
    const float len = norm(view);
    if (!(len > 0)) return {0.01f, 100.0f};  // (view_transform() refuses this camera)
    const Vec3f axis = (1.0f / len) * view;
    float lo = std::numeric_limits<float>::infinity(), hi = 0;
    auto add = [&](const Vec3f& p, float r) {
        const float d = dot(p - cam.eye, axis);
        lo = std::min(lo, d - r);
        hi = std::max(hi, d + r);
    };
    for (const Sphere& s : f.spheres) add({s.x, s.y, s.z}, s.radius);
    for (const Mesh& m : f.meshes)
        for (const Vec3f& p : m.vertices) add(p, 0);
    for (const Segment3& s : f.segments) add(s.a, 0), add(s.b, 0);
    if (!(hi > 0)) return {0.01f * len, 100.0f * len};  // nothing in front: any range
    const float far = 1.02f * hi + 1e-6f;
    const float near = std::max(lo > 0 ? 0.9f * lo : 0.0f, 1e-4f * far);
    return {near, far};
}

}  // namespace

int supersampling(int width, int height) {
    return std::clamp(4096 / std::max({width, height, 1}), 1, 3);
}

Renderer3d::Renderer3d() {
    constexpr const char* kVersion = "#version 330\n";
    sphere_program_ = link_program({kVersion, kSphereVs}, {kVersion, kShade, kSphereFs}, {}, "3D");
    mesh_program_ = link_program({kVersion, kMeshVs}, {kVersion, kShade, kMeshFs}, {}, "3D");
    line_program_ = link_program({kVersion, kLineVs}, {kVersion, kLineFs}, {}, "3D");
    resolve_program_ = link_program({kVersion, kResolveVs}, {kVersion, kResolveFs}, {}, "3D");
}

Renderer3d::~Renderer3d() {
    for (GLuint p : {sphere_program_, mesh_program_, line_program_, resolve_program_})
        glDeleteProgram(p);
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteTextures(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void Renderer3d::ensure_target(int w, int h) {
    if (fbo_ && w == target_w_ && h == target_h_) return;
    if (!fbo_) {
        glGenFramebuffers(1, &fbo_);
        glGenTextures(1, &color_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindTexture(GL_TEXTURE_2D, color_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("GL: the 3D view's " + std::to_string(w) + "x" +
                                 std::to_string(h) + " framebuffer is incomplete (status " +
                                 std::to_string(status) + ")");
    target_w_ = w;
    target_h_ = h;
}

void Renderer3d::draw(const Frame& frame, const PixelBox& area, int width, int height) {
    const int x0 = static_cast<int>(std::lround(area.x0)),
              x1 = static_cast<int>(std::lround(area.x1));
    const int y0 = static_cast<int>(std::lround(area.y0)),
              y1 = static_cast<int>(std::lround(area.y1));
    const int vw = x1 - x0, vh = y1 - y0;
    if (vw < 1 || vh < 1) return;
    const int ss = supersampling(width, height);
    const int tw = vw * ss, th = vh * ss;
    ensure_target(tw, th);

    const Camera& cam = frame.camera;
    const std::array<float, 2> nf = depth_range(frame, cam);
    const ViewTransform v = view_transform(cam, static_cast<float>(vw) / vh, nf[0], nf[1]);
    // the key light: from up and to the left of the camera
    Vec3f light = -0.4f * v.right + 0.75f * v.up + 0.55f * v.back;
    light = (1.0f / norm(light)) * light;

    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, tw, th);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    const Rgba& bg = frame.background;
    glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);

    // clip plane: the kept side is dot(x - point, normal) <= 0
    const bool clip_on = frame.clip.has_value() && norm(frame.clip->normal) > 0;
    Vec3f clip_point{0, 0, 0}, clip_normal{0, 0, 1};
    if (clip_on) {
        clip_point = frame.clip->point;
        clip_normal = (1.0f / norm(frame.clip->normal)) * frame.clip->normal;
    }

    // meshes, each then capped where the clip plane cuts it
    if (!frame.meshes.empty()) {
        set_common(mesh_program_, v, light);
        glUniform1i(loc(mesh_program_, "u_clip_on"), clip_on ? 1 : 0);
        glUniform1i(loc(mesh_program_, "u_cap"), 0);
        glUniform3fv(loc(mesh_program_, "u_clip_point"), 1, clip_point.data());
        glUniform3fv(loc(mesh_program_, "u_clip_normal"), 1, clip_normal.data());
        glEnableVertexAttribArray(0);
        glEnableVertexAttribArray(1);
        for (const Mesh& m : frame.meshes) {
            if (m.triangles.empty() || m.normals.size() != m.vertices.size()) continue;
            const Rgba& c = m.color;
            glUniform4f(loc(mesh_program_, "u_color"), c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f,
                        1.0f);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), m.vertices.data());
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), m.normals.data());
            const GLsizei count = static_cast<GLsizei>(3 * m.triangles.size());
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, m.triangles.data());
            if (!clip_on) continue;

            // parity of the kept surface along each eye ray, whatever is in front
            glClear(GL_STENCIL_BUFFER_BIT);
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_ALWAYS, 0, 0xff);
            glStencilOp(GL_KEEP, GL_INVERT, GL_INVERT);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glDepthMask(GL_FALSE);
            glDepthFunc(GL_ALWAYS);
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, m.triangles.data());
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDepthMask(GL_TRUE);
            glDepthFunc(GL_LESS);

            // the cap: a quad on the plane over the mesh's extent, where the parity is odd
            const Vec3f helper = std::abs(clip_normal[0]) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0};
            Vec3f e1 = cross(clip_normal, helper);
            e1 = (1.0f / norm(e1)) * e1;
            const Vec3f e2 = cross(clip_normal, e1);
            float a0 = 1e30f, a1 = -1e30f, b0 = 1e30f, b1 = -1e30f;
            for (const Vec3f& p : m.vertices) {
                const Vec3f q = p - clip_point;
                a0 = std::min(a0, dot(q, e1)), a1 = std::max(a1, dot(q, e1));
                b0 = std::min(b0, dot(q, e2)), b1 = std::max(b1, dot(q, e2));
            }
            const float pad = 0.01f * std::max(a1 - a0, b1 - b0) + 1e-6f;
            a0 -= pad, a1 += pad, b0 -= pad, b1 += pad;
            const std::array<Vec3f, 6> quad = {
                clip_point + a0 * e1 + b0 * e2, clip_point + a1 * e1 + b0 * e2,
                clip_point + a1 * e1 + b1 * e2, clip_point + a0 * e1 + b0 * e2,
                clip_point + a1 * e1 + b1 * e2, clip_point + a0 * e1 + b1 * e2};
            const std::array<Vec3f, 6> normals = {clip_normal, clip_normal, clip_normal,
                                                  clip_normal, clip_normal, clip_normal};
            glStencilFunc(GL_NOTEQUAL, 0, 0xff);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
            glUniform1i(loc(mesh_program_, "u_cap"), 1);
            glUniform4f(loc(mesh_program_, "u_color"), kCapShade * c[0] / 255.0f,
                        kCapShade * c[1] / 255.0f, kCapShade * c[2] / 255.0f, 1.0f);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), quad.data());
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), normals.data());
            glDrawArrays(GL_TRIANGLES, 0, 6);
            glUniform1i(loc(mesh_program_, "u_cap"), 0);
            glDisable(GL_STENCIL_TEST);
        }
        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
    }

    // spheres, in frame order, in batches (a quad of two triangles each)
    if (!frame.spheres.empty()) {
        set_common(sphere_program_, v, light);
        for (GLuint a : {0u, 1u, 2u, 3u}) glEnableVertexAttribArray(a);
        constexpr std::size_t kBatch = 1 << 15;
        std::vector<SphereVertex> batch;
        batch.reserve(6 * std::min(kBatch, frame.spheres.size()));
        auto flush = [&] {
            if (batch.empty()) return;
            attrib(0, 3, GL_FLOAT, batch, offsetof(SphereVertex, lx));
            attrib(1, 3, GL_FLOAT, batch, offsetof(SphereVertex, cx));
            attrib(2, 1, GL_FLOAT, batch, offsetof(SphereVertex, r));
            attrib(3, 4, GL_UNSIGNED_BYTE, batch, offsetof(SphereVertex, c));
            glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(batch.size()));
            batch.clear();
        };
        for (const Sphere& s : frame.spheres) {
            const Vec3f c{s.x, s.y, s.z};
            if (clip_on && dot(c - clip_point, clip_normal) > 0) continue;
            const Vec3f e = c - v.eye;
            const float d = norm(e);
            if (!(d > 1.001f * s.radius) || v.depth(c) + s.radius < v.near) continue;
            // the silhouette cone meets the plane through the centre across the ray in a
            // circle of radius r d / sqrt(d^2 - r^2); the quad holds it with a little margin
            const float a = 1.02f * s.radius * d / std::sqrt(d * d - s.radius * s.radius);
            const Vec3f w = (1.0f / d) * e;
            Vec3f rt = cross(w, v.up);
            const float rn = norm(rt);
            rt = rn > 1e-6f ? (1.0f / rn) * rt : v.right;
            const Vec3f up = cross(rt, w);
            const Vec3f p00 = -a * rt - a * up, p10 = a * rt - a * up;
            const Vec3f p11 = a * rt + a * up, p01 = -a * rt + a * up;
            for (const Vec3f* p : {&p00, &p10, &p11, &p00, &p11, &p01})
                batch.push_back({(*p)[0], (*p)[1], (*p)[2], s.x, s.y, s.z, s.radius, s.color});
            if (batch.size() >= 6 * kBatch) flush();
        }
        flush();
        for (GLuint a : {0u, 1u, 2u, 3u}) glDisableVertexAttribArray(a);
    }

    // segments, widths in image pixels (times the supersampling)
    if (!frame.segments.empty()) {
        std::vector<LineVertex> lines;
        const float sx = 2.0f / tw, sy = 2.0f / th;  // pixel -> NDC
        auto disc = [&](const std::array<float, 4>& p, float h, Rgba c) {
            const float e = h + 1.0f;
            const float ox = e * sx * p[3], oy = e * sy * p[3];
            const LineVertex q[4] = {{p[0] - ox, p[1] - oy, p[2], p[3], -e, -e, h, c},
                                     {p[0] + ox, p[1] - oy, p[2], p[3], e, -e, h, c},
                                     {p[0] + ox, p[1] + oy, p[2], p[3], e, e, h, c},
                                     {p[0] - ox, p[1] + oy, p[2], p[3], -e, e, h, c}};
            for (int k : {0, 1, 2, 0, 2, 3}) lines.push_back(q[k]);
        };
        for (const Segment3& sg : frame.segments) {
            const std::array<float, 4> a = v.clip(sg.a), b = v.clip(sg.b);
            if (!(a[3] > v.near * 0.5f && b[3] > v.near * 0.5f)) continue;  // behind the eye
            const float h = 0.5f * sg.width_px * ss;
            // direction on screen in pixels, and its normal scaled back to clip units
            const float dx = (b[0] / b[3] - a[0] / a[3]) / sx,
                        dy = (b[1] / b[3] - a[1] / a[3]) / sy;
            const float len = std::sqrt(dx * dx + dy * dy);
            if (len > 0) {
                const float nx = -dy / len * h, ny = dx / len * h;
                const LineVertex q[4] = {
                    {a[0] + nx * sx * a[3], a[1] + ny * sy * a[3], a[2], a[3], 0, h, h, sg.color},
                    {b[0] + nx * sx * b[3], b[1] + ny * sy * b[3], b[2], b[3], 0, h, h, sg.color},
                    {b[0] - nx * sx * b[3], b[1] - ny * sy * b[3], b[2], b[3], 0, -h, h, sg.color},
                    {a[0] - nx * sx * a[3], a[1] - ny * sy * a[3], a[2], a[3], 0, -h, h, sg.color}};
                for (int k : {0, 1, 2, 0, 2, 3}) lines.push_back(q[k]);
            }
            disc(a, h, sg.color);
            disc(b, h, sg.color);
        }
        glUseProgram(line_program_);
        for (GLuint a : {0u, 1u, 2u, 3u}) glEnableVertexAttribArray(a);
        attrib(0, 4, GL_FLOAT, lines, offsetof(LineVertex, x));
        attrib(1, 2, GL_FLOAT, lines, offsetof(LineVertex, lx));
        attrib(2, 1, GL_FLOAT, lines, offsetof(LineVertex, r));
        attrib(3, 4, GL_UNSIGNED_BYTE, lines, offsetof(LineVertex, c));
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(lines.size()));
        for (GLuint a : {0u, 1u, 2u, 3u}) glDisableVertexAttribArray(a);
    }
    glDisable(GL_DEPTH_TEST);

    // resolve into the plot area of the image (GL rows run bottom-up)
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(x0, height - y1, vw, vh);
    glUseProgram(resolve_program_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, color_);
    glUniform1i(loc(resolve_program_, "u_image"), 0);
    glUniform2i(loc(resolve_program_, "u_origin"), x0, height - y1);
    glUniform1i(loc(resolve_program_, "u_factor"), ss);
    const float quad[12] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), quad);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDisableVertexAttribArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glViewport(0, 0, width, height);
}

}  // namespace isph::render
