// Registers every view (each file calls defineView).
import './curve';
import './math';
import './plots';
