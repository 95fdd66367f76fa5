// Registers every exercise (each file calls defineExercise). Order on screen comes from `order`.
import './lagrange';
import './hermite';
import './basis-matrix';
import './blending';
import './continuity';
import './bezier';
import './bspline';
