// Two unions of spheres for union-split.cnt and union-split-all.cnt; the
// upper one says split_union Split.
global_settings { assumed_gamma 1 }
camera { location <0,0,-5> look_at 0 }
light_source { <5,5,-5> rgb 1 }
union {
  sphere {-x,1}
  union { sphere {x,1} sphere {x-y,0.5} }
  pigment {rgb 1}
}
union {
  sphere {-x+y*2,0.5} sphere {x+2*y,0.5}
  split_union Split
  pigment {rgb <1,0,0>}
}
