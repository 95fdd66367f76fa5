import 'katex/dist/katex.min.css';
import './styles.css';
import './app/views';
import './app/lessons';
import { startApp } from './app/app';
import { registerFirstFonts } from './app/fonts';
import { beforeFirstFormula } from './app/tex';

beforeFirstFormula(registerFirstFonts);
startApp(document.getElementById('app')!);
