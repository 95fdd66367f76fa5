import 'katex/dist/katex.min.css';
import './styles.css';
import './app/views';
import './app/lessons';
import './app/fonts';
import { startApp } from './app/app';

startApp(document.getElementById('app')!);
