import 'katex/dist/katex.min.css';
import './styles.css';
import './app/views';
import './app/lessons';
import './app/fonts';
import { startEmbed } from './app/embed';

startEmbed(document.getElementById('app')!);
