# pvbatch tests (label pvbatch)
