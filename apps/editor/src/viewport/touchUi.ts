// Whether the viewport is being used by touch or pen: from the device (a coarse pointer) or from the first touch
// or pen press seen. UI state only: it shows the on-screen transform buttons a keyboard would otherwise stand for.
import { createStore } from 'zustand/vanilla';
import { useStore } from 'zustand';

const coarse = typeof matchMedia === 'function' && matchMedia('(any-pointer: coarse)').matches;

export const touchUi = createStore<{ touch: boolean; sawTouch(): void }>()((set, get) => ({
  touch: coarse,
  sawTouch: () => {
    if (!get().touch) set({ touch: true });
  },
}));

export const useTouchUi = () => useStore(touchUi, (s) => s.touch);
