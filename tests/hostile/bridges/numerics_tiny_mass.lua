-- a mass per length of a gram
bridge { span = 20, EI = 1e10, mass = 1e-3, structure = "prestressed_concrete", ballasted = true, line_speed = 300 }
