# Unit tests of tessera::bake (label bake).
