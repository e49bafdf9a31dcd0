local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local s = string.rep("x", 1 << 27)
for i = 1, 1e9 do local u = s .. "y" end
