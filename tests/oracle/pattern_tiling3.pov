// Tests: the tiling pattern, types 16 to 27 (hexagons with squares and triangles in 3 and 6 bands, rectangle pairs, hexagons ringed by triangles sheared both ways, snub squares, dodecagons with triangles, with hexagons and squares in 3 and 5 bands, Penrose's P1 pentagons, stars, boats and diamonds, kites and darts, rhombs): each tile's value from its centre to its edge in its band, through a colour map with sharp steps, scaled and rotated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 11, -8.5> look_at <0, 0, 0.2> right x*4/3 }
light_source { <0, 30, -30> color rgb 1 }
#declare M = color_map { [0 rgb <1,0,0>] [0.2 rgb <1,1,0>] [0.33 rgb <0,1,0>] [0.34 rgb <0,0.3,0.1>] [0.5 rgb <0,1,1>]
  [0.66 rgb <0,0,1>] [0.67 rgb <0.9,0.8,0.3>] [0.8 rgb <1,0,1>] [0.95 rgb 1] [0.95 rgb 0.2] }
#macro Tile(T, X, Z, S)
  box { <-1.2, -1, -1.2>, <1.2, 0, 1.2> translate <X, 0, Z>
    pigment { tiling T color_map { M } scale S rotate y*(T*13) translate <0.013, 0, 0.021> } }
#end
Tile(16, -3.9, 2.7, 0.35)
Tile(17, -1.3, 2.7, 0.35)
Tile(18, 1.3, 2.7, 0.45)
Tile(19, 3.9, 2.7, 0.35)
Tile(20, -3.9, .1, 0.35)
Tile(21, -1.3, .1, 0.35)
Tile(22, 1.3, .1, 0.35)
Tile(23, 3.9, .1, 0.35)
Tile(24, -3.9, -2.5, 0.35)
Tile(25, -1.3, -2.5, 0.9)
Tile(26, 1.3, -2.5, 0.9)
Tile(27, 3.9, -2.5, 0.9)
