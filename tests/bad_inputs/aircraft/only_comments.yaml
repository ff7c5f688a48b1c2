# an aircraft
# to be written
