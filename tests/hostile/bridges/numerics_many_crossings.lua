-- 4321 speeds, 43210 crossings of the ten trains
bridge { span = 20, EI = 1e10, mass = 15000, speed_step = 0.05, structure = "prestressed_concrete", ballasted = true, line_speed = 300 }
