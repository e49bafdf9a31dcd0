-- Model files cannot reach the operating system.
local p = params { m = { 1, "kg", "mass" } }
os.execute("echo escaped")
