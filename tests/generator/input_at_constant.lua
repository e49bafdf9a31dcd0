-- An input read at a fixed position (a mode shape's value at a point of the
-- deck, as ttbi_modal's deck_37_5 reads it): the generator must read the
-- table at run time, not fold the call into a constant (the verification
-- compares the emitted outputs with GiNaC's on test profiles).
local phi = input("phi", "1", "a shape")
local b = coord("b", "m", "modal coordinate")
kinetic(dot(b) ^ 2 / 2)
potential(b ^ 2 / 2)
duration(1)
output("w_fixed", phi(37.5) * b, "m")
output("w_moving", phi(10 * t) * b, "m")
