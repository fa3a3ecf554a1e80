// Which reflected triangles can put a fragment on the reflector's pixels
// (SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT), for the compactions that build the
// reflected scene's indexed draw (host_compact.comp, host_edges_classify.comp).
// The triangle is drawn with straight edges between the projections of its
// vertices' reflections P, single-sampled, and its fragments only count on
// the reflector's pixels, which lie in the rectangle `rect` (x0, y0, x1, y1:
// x0 <= x < x1). The rasterizer makes a fragment only at a pixel centre
// (k + 0.5) inside the triangle, so a triangle whose bounding box, clipped to
// the rectangle, holds no pixel centre makes none: it is dropped. That covers
// the triangles beside the reflector's rectangle (their P projected off
// screen), the degenerate and the sub-pixel ones (at a million scene vertices
// most of the reflected triangles are far smaller than a pixel). The box is
// widened by kCullMarginPixels on each side for the rasterizer's snapping of
// vertices to its sub-pixel grid (1/256 px with 8 sub-pixel bits) and for
// float rounding between this and the vertex shader's own product.
// GLSL only.
#ifndef SPECULAR_HOST_REFLECTED_CULL_GLSL
#define SPECULAR_HOST_REFLECTED_CULL_GLSL

const float kCullMarginPixels = 1.0 / 64.0;
// What a point behind the eye projects to (no pixel).
const float kBehindEye = 3.0e38;

// The framebuffer pixel of world point p under `worldToPixels` (the view
// projection followed by the viewport), kBehindEye when p is not in front.
vec2 reflectedPixel(mat4 worldToPixels, vec3 p) {
  vec4 h = worldToPixels * vec4(p, 1.0);
  if (!(h.w > 0.0)) return vec2(kBehindEye);
  return h.xy / h.w;
}

// False when the triangle a, b, c (pixels from reflectedPixel) covers no pixel
// centre of `rect`.
bool reflectedTriangleCovers(vec2 a, vec2 b, vec2 c, vec4 rect) {
  bool behindA = a.x >= 1.0e30, behindB = b.x >= 1.0e30, behindC = c.x >= 1.0e30;
  // All behind the eye: clipped whole; some: the clipped part is not bounded by the box.
  if (behindA && behindB && behindC) return false;
  if (behindA || behindB || behindC) return true;
  vec2 lo = max(min(min(a, b), c) - kCullMarginPixels, rect.xy);
  vec2 hi = min(max(max(a, b), c) + kCullMarginPixels, rect.zw);
  // The pixel centres k + 0.5 with lo <= k + 0.5 <= hi, on both axes.
  return all(lessThanEqual(ceil(lo - 0.5), floor(hi - 0.5)));
}

#endif
