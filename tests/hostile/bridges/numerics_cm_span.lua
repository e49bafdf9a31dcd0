-- a 1 cm span: its top mode beyond 1e8 Hz
bridge { span = 0.01, EI = 1e10, mass = 15000, structure = "prestressed_concrete", ballasted = true, line_speed = 300 }
