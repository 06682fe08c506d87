SIMPLICIAL_COMPLEX_D 1
dimension 2
points 3
0 0
1 0
0 1
maximal_simplices 1
0 1 2
