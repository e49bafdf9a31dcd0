-- A train given as moving axle loads on a beam in sine modes (ttb.beam): a list
-- of axle forces P_k at fixed distances x_k behind the first axle, which is at
-- x_front(t) = v t. Each force acts downward while its axle is on the span:
--   Q_i = - sum_k P_k span(v t - x_k, 0, L) phi_i(v t - x_k),
--   phi_i(x) = sqrt(2/L) sin(i pi x / L),
-- the generalised forces of the virtual work -P_k dw(v t - x_k). The mode shape
-- at a moving axle is written as
--   sin(i pi (v t - x_k) / L) = sin(i a) cos(i b_k) - cos(i a) sin(i b_k),
--   a = pi v t / L,  b_k = pi x_k / L,
-- so the generated code computes sin(i a) and cos(i a) once per time for every
-- axle and mode (by the recurrence of multiple angles), and cos(i b_k),
-- sin(i b_k) once per parameter set: an axle costs a window and a few products
-- per mode, however many axles the train has.
-- x_k and P_k may be numbers or parameter expressions: an axle with P_k = 0 at
-- a parameter set is absent there (one model then serves trains of different
-- lengths; ttb.en1991.hslm and models/hslm_bridge.lua).
local axle_loads = {}

-- The beam's deflection under the axle x behind the first: w(v t - x, t), zero
-- off the span, with the mode shapes written as above. x may be a parameter
-- expression.
function axle_loads.deflection(b, v, x)
  require_parameter(x, "axle_loads: axle position x")
  local a, bk = pi * v * t / b.L, pi * x / b.L
  local w = 0
  for i = 1, b.modes do
    w = w + sqrt(2 / b.L) * (sin(i * a) * cos(i * bk) - cos(i * a) * sin(i * bk)) * b.q[i]
  end
  return span(v * t - x, 0, b.L) * w
end

-- The beam under axles whose first is at v t, as a rail for ttb.contact:
-- rail:w(x) = deflection(b, v, v t - x) for an axle at x(t).
function axle_loads.rail(b, v)
  return { w = function(_, x) return axle_loads.deflection(b, v, v * t - x) end }
end

-- opts: beam (ttb.beam), v (speed), axles = { { x = x_1, P = P_1 }, ... }.
-- Returns nothing: the loads are declared.
function axle_loads.on_beam(opts)
  local b, v, axles = opts.beam, opts.v, opts.axles
  assert(b and v and axles, "axle_loads.on_beam: beam, v and axles are required")
  require_parameter(v, "axle_loads: speed v")
  for k, axle in ipairs(axles) do
    require_parameter(axle.P, "axle_loads: force P of axle " .. k)
    load(-axle.P, axle_loads.deflection(b, v, axle.x))
  end
end

return axle_loads
