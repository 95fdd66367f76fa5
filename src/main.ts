import 'katex/dist/katex.min.css';
import './styles.css';
import './app/views';
import './app/lessons';
import './app/fonts';
import { startApp } from './app/app';

// The built page names KaTeX's script here (vite.config.ts); the app loads it after the first screen.
startApp(document.getElementById('app')!, (document.currentScript as HTMLScriptElement | null)?.dataset.katex);
