-- The high-speed load model HSLM-A of EN 1991-2:2003, Annex E (Figure E.1 and
-- Table E.1): ten universal trains HSLM-A1 ... A10 given as point forces
-- (axle loads) at fixed spacings. Plain data and plain Lua: model files load it
-- with require "ttb.en1991.hslm", and `ttb check` reads the same file through the
-- sandbox, so the trains are written down once (docs/hslm.md has the sources).
--
-- Each train: a power car, an end coach, N intermediate coaches of length D,
-- an end coach and a power car; the coaches share articulated bogies of axle
-- spacing d, every axle carries the force P. Counted from the first axle
-- (x = 0, positions behind it):
--   power car       x = 0, 3, 14, 17                (3 m bogies, 11 m between them)
--   end coach       x = 17 + 2 * 3.525 = 24.05, 27.05   (3.525 m from each axle to
--                   the car end: power-car overhang + end-coach overhang), then
--                   15 m to the first articulated bogie
--   articulated     bogie j = 0 .. N at x = 42.05 + j D and 42.05 + j D + d
--   (then the mirror image: 15 m, the end coach's 3 m bogie, 2 * 3.525 m, the
--   power car 3, 11, 3 m)
-- so 4 + 2 + 2 (N + 1) + 2 + 4 = 2 N + 14 axles over 84.1 + N D + d metres.
-- The regular spacing of the bogies, D, sets the resonance speeds
-- v_i = n_0 D / i of a bridge of first frequency n_0.
local hslm = {}

-- Table E.1: N intermediate coaches, coach length D [m], bogie axle spacing d [m],
-- axle force P [N].
hslm.trains = {
  { name = "A1",  N = 18, D = 18, d = 2.0, P = 170e3 },
  { name = "A2",  N = 17, D = 19, d = 3.5, P = 200e3 },
  { name = "A3",  N = 16, D = 20, d = 2.0, P = 180e3 },
  { name = "A4",  N = 15, D = 21, d = 3.0, P = 190e3 },
  { name = "A5",  N = 14, D = 22, d = 2.0, P = 170e3 },
  { name = "A6",  N = 13, D = 23, d = 2.0, P = 180e3 },
  { name = "A7",  N = 13, D = 24, d = 2.0, P = 190e3 },
  { name = "A8",  N = 12, D = 25, d = 2.5, P = 190e3 },
  { name = "A9",  N = 11, D = 26, d = 2.0, P = 210e3 },
  { name = "A10", N = 11, D = 27, d = 2.0, P = 210e3 },
}

-- Figure E.1: the fixed dimensions of power cars and end coaches [m].
hslm.power_car = { 0, 3, 14, 17 }   -- axles of the leading power car
hslm.overhang = 3.525               -- last power-car axle to the car end, and car end to the
                                    -- first end-coach axle
hslm.end_bogie = 3                  -- axle spacing of the end coach's own bogie
hslm.end_to_articulated = 15        -- end-coach bogie to the first articulated bogie

-- The largest number of axles (HSLM-A1: 2 * 18 + 14 = 50).
hslm.max_axles = 0
for _, tr in ipairs(hslm.trains) do
  hslm.max_axles = math.max(hslm.max_axles, 2 * tr.N + 14)
end

-- The axle positions (behind the first axle, ascending) of a train given by
-- N, D and d: a list of 2 N + 14 numbers.
function hslm.positions(tr)
  local x = {}
  for _, a in ipairs(hslm.power_car) do x[#x + 1] = a end
  local e = hslm.power_car[#hslm.power_car] + 2 * hslm.overhang
  x[#x + 1] = e
  x[#x + 1] = e + hslm.end_bogie
  local a0 = e + hslm.end_bogie + hslm.end_to_articulated
  for j = 0, tr.N do
    x[#x + 1] = a0 + j * tr.D
    x[#x + 1] = a0 + j * tr.D + tr.d
  end
  -- the rear half mirrors the front: the same gaps, taken backwards
  local front = #hslm.power_car + 2
  local last = x[#x]
  for k = front, 1, -1 do x[#x + 1] = last + (x[front + 1] - x[k]) end
  return x
end

-- The distance from the first axle to the last.
function hslm.length(tr)
  local x = hslm.positions(tr)
  return x[#x]
end

return hslm
