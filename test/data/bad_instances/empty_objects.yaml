# expect: no objects
objects: []
