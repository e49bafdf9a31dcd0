-- a deck so soft that the modes to 30 Hz need more finite elements than the check allows
bridge { span = 1000, EI = 1e6, mass = 1e6, structure = "steel_composite", ballasted = true,
         line_speed = 300, deck = "fe" }
