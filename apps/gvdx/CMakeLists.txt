# the gvdx command line
