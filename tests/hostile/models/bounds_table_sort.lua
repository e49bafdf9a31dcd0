local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local t = {}
for i = 1, 1e6 do t[i] = i end
for i = 1, 1e9 do table.sort(t) end
