["Navion", 2750]
