-- A mass on a spring whose stiffness is the k of the user's block my.block
-- (cache_key.sh puts different my/block.lua files beside copies of this file
-- and on TTB_PATH): `ttb info` shows which block the loaded model was made of.
local blk = require "my.block"
local p = params { m = { 1, "kg", "mass" }, k = { blk.k, "N/m", "stiffness" } }
local x = coord("x", "m")
kinetic(p.m * dot(x) ^ 2 / 2)
potential(p.k * x ^ 2 / 2)
output("x", x, "m")
