import 'katex/dist/katex.min.css';
import './styles.css';
import './app/views';
import './app/lessons';
import { startEmbed } from './app/embed';
import { registerFirstFonts } from './app/fonts';
import { beforeFirstFormula } from './app/tex';

beforeFirstFormula(registerFirstFonts);
startEmbed(document.getElementById('app')!);
