local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local s = ("a"):rep(200):match("^(.-)(.-)(.-)(.-)(.-)(.-)b")
