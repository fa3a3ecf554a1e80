// Warm start for the solver's compute shaders (included after shared/solver.h
// and the Vertices / Results buffers): each answer's direction from O is kept
// in its SolverResult's reserved words, and the next solve of that vertex
// starts there when that answer converged and the vertex moved little. The
// vertex's motion since then is the w of its position (host_transform.comp:
// the distance it moved in the solve's space, negative when unknown).

// Octahedral map of a unit vector onto [-1, 1]^2 and back (float bit
// patterns keep the direction to float precision).
vec2 octahedralEncode(vec3 d) {
  d /= abs(d.x) + abs(d.y) + abs(d.z);
  vec2 e = d.xy;
  if (d.z < 0.0f) e = (1.0f - abs(d.yx)) * vec2(d.x >= 0.0f ? 1.0f : -1.0f, d.y >= 0.0f ? 1.0f : -1.0f);
  return e;
}

vec3 octahedralDecode(vec2 e) {
  vec3 d = vec3(e, 1.0f - abs(e.x) - abs(e.y));
  if (d.z < 0.0f) d.xy = (1.0f - abs(d.yx)) * vec2(d.x >= 0.0f ? 1.0f : -1.0f, d.y >= 0.0f ? 1.0f : -1.0f);
  return normalize(d);
}

// The kept direction when it is still a valid start, else zero (the arc start).
vec3 warmStartDirection(SolverParams p, SolverResult previous, vec4 vertex) {
  if ((p.flags & SPEC_SOLVER_WARM_USE) == 0u || previous.status != SPEC_SOLVER_CONVERGED) return vec3(0.0f);
  float motion = vertex.w;
  if (!(motion >= 0.0f) || motion > SPEC_SOLVER_WARM_MAX_MOTION * length(vertex.xyz - vec3(p.origin)))
    return vec3(0.0f);
  vec3 d = octahedralDecode(vec2(uintBitsToFloat(previous.reserved0), uintBitsToFloat(previous.reserved1)));
  return isFinite3(d) ? d : vec3(0.0f);
}

void keepWarmStart(SolverParams p, inout SolverResult result) {
  if ((p.flags & SPEC_SOLVER_WARM_KEEP) == 0u) return;
  vec3 fromOrigin = vec3(result.pointLength) - vec3(p.origin);
  vec2 e = dot(fromOrigin, fromOrigin) > 0.0f ? octahedralEncode(normalize(fromOrigin)) : vec2(0.0f, 0.0f);
  result.reserved0 = floatBitsToUint(e.x);
  result.reserved1 = floatBitsToUint(e.y);
}

// solveVertex from the kept start where valid, keeping this answer's (with
// flags 0, exactly solveVertex: one code path, since llvmpipe would run both
// sides of a branch on a push constant). A warm-started solve that does not
// converge is solved again from the arc start, so the warm start never loses
// a reflection the arc start finds: on a reflector that is not convex the kept
// point can lie on a branch of reflections that has just ended (two of a
// vertex's reflections meeting and vanishing as the eye moves), where the
// iteration stalls (max_iterations) or ends on the back (no_reflection), and
// the vertex came back converged on the next frame's arc start.
SolverResult solveVertexWarm(SolverParams p, SolverResult previous, vec4 vertex) {
  vec3 warm = warmStartDirection(p, previous, vertex);
  SolverResult result = solveVertexFrom(p, vertex.xyz, warm);
  if (result.status != SPEC_SOLVER_CONVERGED && dot(warm, warm) > 0.0f) {
    uint spent = result.iterations;
    result = solveVertexFrom(p, vertex.xyz, vec3(0.0f));
    result.iterations += spent;
  }
  keepWarmStart(p, result);
  return result;
}
