// Registers every lesson (each file calls defineLesson). Order on screen comes from `order`.
import './hermite';
import './catmull-rom';
import './bezier';
import './continuity';
import './lagrange';
import './drawing';
import './representations';
import './bspline';
import './degree';
import './compare';
