/** 中文 (zh-CN): typed by the English catalogue's shape, so no key can be missing. */
import type { Messages } from '../messages';
import { app } from './app';
import { lesson } from './lesson';
import { playback } from './playback';
import { presenter } from './presenter';
import { handout } from './handout';
import { a11y } from './a11y';
import { plots } from './plots';
import { explain } from './explain';
import { embed } from './embed';
import { playground } from './playground';
import { params } from './params';
import { thetaSpace } from './theta-space';
import { basin } from './basin';
import { race } from './race';
import { analysis } from './analysis';
import { motion } from './motion';
import { home } from './home';
import { exercise } from './exercise';
import { notation } from './notation';
import { errors } from './errors';
import { scene } from './scene';

export const zh: Messages = {
  app,
  lesson,
  playback,
  presenter,
  handout,
  a11y,
  plots,
  explain,
  embed,
  playground,
  params,
  thetaSpace,
  basin,
  race,
  analysis,
  motion,
  home,
  exercise,
  notation,
  errors,
  scene,
};
