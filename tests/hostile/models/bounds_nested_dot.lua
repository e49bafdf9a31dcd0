local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
local e = x
for i = 1, 25 do e = sin(e) * cos(e) + e end
kinetic(p.m * dot(e)^2 / 2)
