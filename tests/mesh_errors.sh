#!/bin/sh
# tests/mesh_errors.sh — bad mesh input gives located errors / documented warnings with exact
# texts, never a crash: face index out of range, counts that disagree with the lists, degenerate
# triangles, non-finite coordinates, bad texture and normal indices, short polygons.
set -u
prt=${PRT:-}
if [ -z "$prt" ]; then
    for cand in ./prt "$(dirname "$0")/../prt"; do
        if [ -x "$cand" ]; then prt=$cand; break; fi
    done
fi
[ -n "$prt" ] && [ -x "$prt" ] || { echo "mesh_errors: no prt binary"; exit 99; }
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
fails=0; n=0
hdr='camera { location <0,0,-3> look_at 0 } light_source { <1,2,-3> rgb 1 }'

# check NAME WANT_STATUS EXPECTED_TEXT SCENE_BODY: the scene is the header line, then the body
# on line 2; EXPECTED_TEXT must appear verbatim in prt's stderr.
check() {
    name=$1; want=$2; text=$3; body=$4
    n=$((n + 1))
    printf '%s\n%s\n' "$hdr" "$body" >"$tmp/$name.pov"
    "$prt" "$tmp/$name.pov" +W8 +H6 -o "$tmp/$name.png" >"$tmp/$name.out" 2>"$tmp/$name.err"
    st=$?
    if [ $st -ge 128 ]; then
        echo "FAIL $name: crashed (status $st)"; fails=$((fails + 1)); return
    fi
    if [ "$want" = error ] && [ $st -eq 0 ]; then
        echo "FAIL $name: expected an error, prt succeeded"; fails=$((fails + 1)); return
    fi
    if [ "$want" = ok ] && [ $st -ne 0 ]; then
        echo "FAIL $name: expected success, status $st"; cat "$tmp/$name.err"; fails=$((fails + 1)); return
    fi
    if ! grep -qF -- "$text" "$tmp/$name.err"; then
        echo "FAIL $name: expected '$text' in:"; sed 's/^/    /' "$tmp/$name.err"; fails=$((fails + 1)); return
    fi
    echo "ok   $name"
}

check face_index error "$tmp/face_index.pov:2:75: error: Mesh face index out of range: 5 (vertex_vectors has 3)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,5> } }'
check face_negative error "error: Mesh face index out of range: -1 (vertex_vectors has 3)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,-1> } }'
check vertex_count_short error "$tmp/vertex_count_short.pov:2:9: error: vertex_vectors: 4 vectors announced but only 3 given" \
 'mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }'
check vertex_count_long error "error: vertex_vectors: more vectors than the 2 announced" \
 'mesh2 { vertex_vectors { 2, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }'
check face_count_short error "error: face_indices: 2 index triples announced but only 1 given" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 2, <0,1,2> } }'
check face_count_long error "error: face_indices: more index triples than the 1 announced" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2>, <0,2,1> } }'
check normal_index error "error: Mesh normal index out of range: 3 (normal_vectors has 1)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } normal_vectors { 1, <0,0,1> } face_indices { 1, <0,1,2> } normal_indices { 1, <0,0,3> } }'
check normal_count error "error: normal_indices has 2 entries but face_indices has 1" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } normal_vectors { 1, <0,0,1> } face_indices { 1, <0,1,2> } normal_indices { 2, <0,0,0>, <0,0,0> } }'
check texture_index error "error: Texture index out of range in mesh2: 3 (texture_list has 1)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } texture_list { 1, texture { pigment { rgb 1 } } } face_indices { 1, <0,1,2>, 3 } }'
check texture_no_list error "error: Texture index out of range in mesh2: 0 (texture_list has 0)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2>, 0 } }'
check degenerate_mesh2 ok "warning: mesh2: 1 degenerate triangle(s) dropped" \
 'mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <2,0,0>, <0,1,0> } face_indices { 2, <0,1,2>, <0,1,3> } pigment { rgb 1 } }'
check degenerate_mesh ok "warning: mesh: 1 degenerate triangle(s) dropped" \
 'mesh { triangle { <0,0,0>, <1,0,0>, <2,0,0> } triangle { <0,0,0>, <1,0,0>, <0,1,0> } pigment { rgb 1 } }'
check all_degenerate error "error: No triangles in triangle mesh." \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <2,0,0> } face_indices { 1, <0,1,2> } }'
check empty_mesh error "error: No triangles in triangle mesh." 'mesh { }'
check degenerate_triangle ok "warning: Degenerate triangle. Please remove." \
 'triangle { <0,0,0>, <1,1,1>, <2,2,2> pigment { rgb 1 } }'
check smooth_inconsistent ok "warning: Degenerate triangle. Please remove." \
 'smooth_triangle { <0,0,0>, <0,0,1>, <1,0,0>, <0,0,1>, <0,1,0>, <0,0,-1> pigment { rgb 1 } }'
check nonfinite_vertex error "error: mesh2 vertex has a non-finite coordinate (NaN or infinity)" \
 'mesh2 { vertex_vectors { 3, <0,0,1e308*10>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }'
check nonfinite_triangle error "error: triangle vertex has a non-finite coordinate (NaN or infinity)" \
 'triangle { <0,0,0>, <1,0,-1e308*10>, <0,1,0> }'
check polygon_short error "error: Polygon needs at least three points." 'polygon { 2, <0,0>, <1,0> }'
check polygon_open ok "warning: Polygon not closed. Closing it." 'polygon { 3, <0,0>, <1,0>, <0,1> pigment { rgb 1 } }'
check polygon_count error "error: polygon: 4 points announced but only 3 given" 'polygon { 4, <0,0>, <1,0>, <0,1> }'
check polygon_collinear ok "warning: polygon points are collinear: the polygon is ignored (as POV-Ray does)" \
 'polygon { 4, <0,0>, <1,0>, <2,0>, <0,0> pigment { rgb 1 } }'
check polygon_noncoplanar ok "warning: polygon points are not coplanar: the polygon is ignored (as POV-Ray does)" \
 'polygon { 5, <0,0,0>, <1,0,0>, <1,1,1>, <0,1,0>, <0,0,0> pigment { rgb 1 } }'
check no_vertices error "error: mesh2 needs vertex_vectors" 'mesh2 { face_indices { 1, <0,1,2> } }'

check uv_index error "$tmp/uv_index.pov:2:132: error: Mesh UV index out of range: 2 (uv_vectors has 2)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } uv_vectors { 2, <0,0>, <1,0> } face_indices { 1, <0,1,2> } uv_indices { 1, <0,1,2> } }'
check uv_count error "error: uv_indices has 2 entries but face_indices has 1" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } uv_vectors { 3, <0,0>, <1,0>, <0,1> } face_indices { 1, <0,1,2> } uv_indices { 2, <0,1,2>, <0,1,2> } }'
check uv_missing_indices error "error: mesh2: uv_vectors has 2 entries but vertex_vectors has 3: uv_indices are needed" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } uv_vectors { 2, <0,0>, <1,0> } face_indices { 1, <0,1,2> } }'
check uv_ok ok "" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } uv_vectors { 3, <0,0>, <1,0>, <0,1> } face_indices { 1, <0,1,2> } pigment { rgb 1 } }'
check uv_mesh_ok ok "" \
 'mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <0,0,0>, <0,1,0>, <-1,0,0> uv_vectors <0,0>, <1,0>, <0,1> } pigment { rgb 1 } }'
check uv_mesh_nonfinite error "error: mesh triangle uv vector has a non-finite coordinate (NaN or infinity)" \
 'mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> uv_vectors <0,0>, <1e308*10,0>, <0,1> } }'

# packed literal runs (A_NUMLIST) read through the evaluator's cursor when the block also holds a
# directive: values and error locations as in the fast path
check packed_slow_index error "$tmp/packed_slow_index.pov:2:84: error: Mesh face index out of range: 5 (vertex_vectors has 3)" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 2, <0,1,2>, <0,1,5> #declare Q = 1; } }'
check packed_slow_ok ok "" \
 'mesh2 { vertex_vectors { 3, <0,0,0>, #declare A = <1,0,0>; A, <0,1,0> } face_indices { 1, <0,1,2> } pigment { rgb 1 } }'
check packed_short error "error: vertex_vectors: 4 vectors announced but only 3 given" \
 'mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> #declare Q = 1; } face_indices { 1, <0,1,2> } }'

echo "mesh_errors: $((n - fails)) of $n passed"
[ $fails -eq 0 ]
