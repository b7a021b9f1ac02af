# Tests of the data-side classes; none of them renders.
