-- a deck of finite elements under coupled vehicles (not supported)
bridge { span = 20, EI = 6e10, mass = 25000, structure = "prestressed_concrete", ballasted = true,
         line_speed = 300, deck = "fe", vehicles = "coupled" }
