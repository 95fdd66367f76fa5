import 'katex/dist/katex.min.css';
import './styles.css';
import './app/views';
import './app/lessons';
import './app/fonts';
import { startEmbed } from './app/embed';

// The built page names KaTeX's script here (vite.config.ts); the embed loads it only if a view typesets.
startEmbed(document.getElementById('app')!, (document.currentScript as HTMLScriptElement | null)?.dataset.katex);
