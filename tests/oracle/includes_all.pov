// Tests: issue 4's standard include files, all in one scene, each used for something:
// colors/consts/finish/golds/metals/glass/ior/textures declarations, math.inc and
// rand.inc macros, transforms.inc transform macros, strings.inc and arrays.inc
// helpers, shapes.inc objects; stones.inc and woods.inc are only included (their
// patterns are not supported yet, and stay unused).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "consts.inc"
#include "finish.inc"
#include "golds.inc"
#include "metals.inc"
#include "glass.inc"
#include "ior.inc"
#include "math.inc"
#include "transforms.inc"
#include "rand.inc"
#include "strings.inc"
#include "arrays.inc"
#include "shapes.inc"
#include "textures.inc"
#include "stones.inc"
#include "woods.inc"

camera { location <0.4, 3.1, -7.2> look_at <0, 0.9, 0> angle 50 }
light_source { <-4.3, 7.1, -5.2> color White }
light_source { <5.1, 4.2, -2.9> color Gray40 }
background { color MidnightBlue }

// arrays.inc: a sorted array of heights; math.inc: VDist and Interpolate
#declare H = array[5] { 0.9, 0.3, 1.4, 0.6, 1.1 }
Sort_Array(H)
#declare Gap = VDist(<0, 0, 0>, <3, 4, 0>) / 5;          // 1
#for (I, 0, 4)
  box { <-0.25, 0, -0.25>, <0.25, min(max(H[I], 0.4), 1.2), 0.25>
        translate <Interpolate(I, 0, 4, -3.0, -0.6, 1) * Gap, 0, 1.6>
        texture { T_Gold_3C } }
#end

// rand.inc: a field of small spheres at VRand_In_Box positions, RRand radii
#declare S = seed(1234);
#for (I, 1, 24)
  sphere { VRand_In_Box(<-3.5, 0, -3>, <3.5, 0, -0.8>, S) + y * 0.12, RRand(0.08, 0.16, S)
           pigment { color rgb <Rand_Normal(0.6, 0.1, S), 0.4, 0.3> } finish { Dull } }
#end

// transforms.inc and metals.inc: a chrome box reoriented from y to a diagonal
box { <-0.15, -0.6, -0.15>, <0.15, 0.6, 0.15>
      transform { Reorient_Trans(y, <1, 1, 0>) }
      transform { Axis_Rotate_Trans(y, 20) }
      translate <2.4, 0.9, 0.4>
      texture { T_Chrome_4D } }

// glass.inc and ior.inc
sphere { <0, 0.8, -0.2>, 0.8
         pigment { color Col_Glass_Clear } finish { F_Glass1 } interior { ior iorCrownGlass } }

// shapes.inc: a rounded box with finish.inc's Shiny; textures.inc's Polished_Chrome
object { Round_Box(<-0.5, 0, -0.5>, <0.5, 0.7, 0.5>, 0.15, no) translate <-2.2, 0, -0.4>
         pigment { color Coral } finish { Shiny } }
sphere { <1.4, 0.35, -1.6>, 0.35 texture { Polished_Chrome } }

// strings.inc: the file must accept a string built by its macro
#declare Label = CRGBStr(<0.25, 0.5, 0.75>, 0, 2);
#if (strlen(Label) < 5) #error "CRGBStr gave a short string" #end

plane { y, 0 pigment { checker color Wheat color Tan scale 0.9 } finish { ambient 0.1 diffuse 0.7 } }
