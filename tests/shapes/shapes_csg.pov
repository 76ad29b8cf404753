// Tests: glass torus (sturm), cone with the big end second, disc as a half-space in CSG, an unclosed polygon, a paraboloid quadric cut by a box, a closed mesh with inside_vector in a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.4, 0> right x*4/3 }
light_source { <-4, 9, -7> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
// a glass torus (sturm) and a cone with the big end second
torus { 0.8, 0.3 sturm rotate x*90 translate <-2,0.4,0> pigment { rgbf <0.9,1,0.9,0.8> } interior { ior 1.4 } }
cone { <-0.3,-1,0>, 0.2, <0.2,1,0.3>, 0.7 pigment { rgb <1,0.5,0.2> } finish { reflection 0.3 } }
// disc as a half-space in CSG: a sphere cut flat
intersection { sphere { 0, 0.8 } disc { <0,0.1,0>, <0.3,1,0>, 0.5 } translate <1.8,0,0> pigment { rgb <0.2,0.6,1> } }
// unclosed polygon (POV closes it, with a warning)
polygon { 4, <-0.5,1.6,0.1>, <0.6,1.7,0.1>, <0.4,2.6,0.1>, <-0.3,2.5,0.1> pigment { rgb <1,1,0.3> } }
// paraboloid y = x^2 + z^2 cut by a box
intersection { quadric { <1,0,1>, <0,0,0>, <0,-1,0>, 0 } box { <-1,-0.1,-1>, <1,1,1> } scale 0.6 translate <2.2,1.2,1> pigment { rgb <0.9,0.2,0.5> } }
// a closed mesh with inside_vector in a difference
difference {
  mesh {
    triangle { <-1,-1,-1>, <1,-1,-1>, <1,1,-1> } triangle { <-1,-1,-1>, <1,1,-1>, <-1,1,-1> }
    triangle { <-1,-1,1>, <1,1,1>, <1,-1,1> } triangle { <-1,-1,1>, <-1,1,1>, <1,1,1> }
    triangle { <-1,-1,-1>, <-1,1,1>, <-1,-1,1> } triangle { <-1,-1,-1>, <-1,1,-1>, <-1,1,1> }
    triangle { <1,-1,-1>, <1,-1,1>, <1,1,1> } triangle { <1,-1,-1>, <1,1,1>, <1,1,-1> }
    triangle { <-1,-1,-1>, <1,-1,1>, <1,-1,-1> } triangle { <-1,-1,-1>, <-1,-1,1>, <1,-1,1> }
    triangle { <-1,1,-1>, <1,1,-1>, <1,1,1> } triangle { <-1,1,-1>, <1,1,1>, <-1,1,1> }
    inside_vector <0.1,0.2,1>
  }
  sphere { <0,0,-1>, 0.8 }
  scale 0.45 rotate y*25 translate <-1.0,-0.5,-2.2>
  pigment { rgb <0.4,1,0.4> }
}
